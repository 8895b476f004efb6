#include "stereo/rectification.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "detector/errors.h"
#include "test_scenes.h"

namespace fj::core {
namespace {

TEST(Rectification, TablePointsShareARowAndKeepTheirDepth) {
  const StereoCalibration c = test::testRig({1024, 768});
  const StereoRectification r = StereoRectification::compute(c);
  EXPECT_FALSE(r.vertical);
  EXPECT_NEAR(r.baselineMm(), c.baselineMm(), 1e-9);
  EXPECT_NEAR(r.focalPx(), 0.25 * (c.left.fx + c.left.fy + c.right.fx + c.right.fy), 1e-9);
  EXPECT_EQ(r.P2(1, 3), 0.0);
  EXPECT_LT(r.P2(0, 3), 0.0);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> x(-140, 140), y(-110, 110), z(0, 60);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const Eigen::Vector2d raw_l = *c.left.project(p), raw_r = *c.right.project(p);
    const Eigen::Vector2d rl = r.leftToRectified(raw_l), rr = r.rightToRectified(raw_r);
    EXPECT_NEAR(rl.y(), rr.y(), 1e-6);
    // The rectified cameras are the same projection.
    EXPECT_LT((*r.left.project(p) - rl).norm(), 1e-6);
    EXPECT_LT((*r.right.project(p) - rr).norm(), 1e-6);
    // And the maps go back.
    EXPECT_LT((r.leftFromRectified(rl) - raw_l).norm(), 1e-6);
    EXPECT_LT((r.rightFromRectified(rr) - raw_r).norm(), 1e-6);
    // Q turns (x, y, disparity) into the point in rectified-left coordinates.
    const Eigen::Vector4d h = r.Q * Eigen::Vector4d(rl.x(), rl.y(), rl.x() - rr.x(), 1.0);
    const Eigen::Vector3d q = h.head<3>() / h(3);
    EXPECT_LT((q - r.left.toCamera(p)).norm(), 1e-6);
  }
}

TEST(Rectification, KeepsTheImageContentInView) {
  // Each raw optical axis lands at the image centre, so a hand near the raw images' edges stays in
  // the rectified images (a common principal point would zoom in by ~20 % for this rig).
  const StereoCalibration c = test::testRig({1024, 768});
  const StereoRectification r = StereoRectification::compute(c);
  for (const auto& [to_rect, cam] : {std::pair{&StereoRectification::leftToRectified, &c.left},
                                     std::pair{&StereoRectification::rightToRectified, &c.right}}) {
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(20, 20), Eigen::Vector2d(1003, 20),
                                          Eigen::Vector2d(20, 747), Eigen::Vector2d(1003, 747)}) {
      const Eigen::Vector2d q = (r.*to_rect)(corner);
      EXPECT_GT(q.x(), -40);
      EXPECT_LT(q.x(), 1063);
      EXPECT_GT(q.y(), -40);
      EXPECT_LT(q.y(), 807);
    }
    (void)cam;
  }
}

TEST(Rectification, RemapsImagesConsistentlyWithThePointMaps) {
  const StereoCalibration c = test::testRig({640, 480});
  const StereoRectification r = StereoRectification::compute(c);
  // A bright dot in the raw left image ends up where leftToRectified says.
  cv::Mat raw(480, 640, CV_8UC3, cv::Scalar(0, 0, 0));
  const Eigen::Vector2d dot(410.0, 150.0);
  cv::circle(raw, cv::Point(410, 150), 3, cv::Scalar(255, 255, 255), cv::FILLED);
  const cv::Mat rect = r.rectifyLeft(raw);
  ASSERT_EQ(rect.size(), raw.size());
  cv::Mat grey;
  cv::cvtColor(rect, grey, cv::COLOR_BGR2GRAY);
  const cv::Moments m = cv::moments(grey, false);
  const Eigen::Vector2d centroid(m.m10 / m.m00, m.m01 / m.m00);
  EXPECT_LT((centroid - r.leftToRectified(dot)).norm(), 0.3);
}

TEST(Rectification, RefusesAnInvalidCalibration) {
  StereoCalibration c = test::testRig();
  c.T.setZero();
  EXPECT_THROW(StereoRectification::compute(c), Error);
}

}  // namespace
}  // namespace fj::core
