#include "geometry/pinhole_camera.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <random>

#include "detector/errors.h"

namespace fj::core {
namespace {

// A tilted camera with strong distortion, to exercise every term of the model.
PinholeCamera tiltedCamera() {
  PlumbBob d{-0.21, 0.09, 0.0012, -0.0009, -0.015};
  return PinholeCamera::lookAt({800, 600}, 910.0, 905.0, 402.5, 297.0, d, {40.0, -180.0, 520.0},
                               {10.0, 20.0, 0.0}, {1.0, 0.1, 0.0});
}

std::vector<Eigen::Vector3d> pointsInView(const PinholeCamera& cam, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  while (static_cast<int>(pts.size()) < n) {
    const Eigen::Vector2d px(u(rng) * (cam.image_size.width - 1),
                             u(rng) * (cam.image_size.height - 1));
    const Ray ray = cam.backProject(px);
    pts.push_back(ray.at(300.0 + 400.0 * u(rng)));
  }
  return pts;
}

TEST(PinholeCamera, MatchesOpenCvProjectPoints) {
  for (const PinholeCamera& cam : {defaultTopDownCamera(), tiltedCamera()}) {
    const auto pts = pointsInView(cam, 200, 1);
    std::vector<cv::Point3d> obj;
    for (const auto& p : pts) obj.emplace_back(p.x(), p.y(), p.z());
    cv::Mat rvec;
    cv::Matx33d R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = cam.R(r, c);
    cv::Rodrigues(R, rvec);
    const cv::Vec3d tvec(cam.t.x(), cam.t.y(), cam.t.z());
    std::vector<cv::Point2d> img;
    cv::projectPoints(obj, rvec, tvec, cam.cameraMatrixCv(), cam.distCoeffsCv(), img);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto px = cam.project(pts[i]);
      ASSERT_TRUE(px);
      EXPECT_NEAR(px->x(), img[i].x, 1e-6);
      EXPECT_NEAR(px->y(), img[i].y, 1e-6);
    }
  }
}

TEST(PinholeCamera, ProjectBackProjectRoundTrip) {
  for (const PinholeCamera& cam : {defaultTopDownCamera(), tiltedCamera()}) {
    const auto pts = pointsInView(cam, 300, 2);
    for (const auto& p : pts) {
      const Eigen::Vector2d px = *cam.project(p);
      const Ray ray = cam.backProject(px);
      // The ray through the projection passes through the point.
      const Eigen::Vector3d v = p - ray.origin;
      const double off = (v - v.dot(ray.direction) * ray.direction).norm();
      EXPECT_LT(off, 1e-7) << "mm off the ray";
      EXPECT_NEAR(ray.direction.norm(), 1.0, 1e-12);
      // And a point on the ray projects back to the pixel.
      const Eigen::Vector2d again = *cam.project(ray.at(123.0));
      EXPECT_LT((again - px).norm(), 1e-8);
    }
  }
}

TEST(PinholeCamera, UndistortedProjectionAndUndistortion) {
  const PinholeCamera cam = tiltedCamera();
  const auto pts = pointsInView(cam, 100, 3);
  std::vector<cv::Point2d> distorted;
  for (const auto& p : pts) {
    const Eigen::Vector2d d = *cam.project(p);
    distorted.emplace_back(d.x(), d.y());
  }
  std::vector<cv::Point2d> ideal;
  cv::undistortPoints(
      distorted, ideal, cam.cameraMatrixCv(), cam.distCoeffsCv(), cv::noArray(),
      cam.cameraMatrixCv(),
      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 200, 1e-15));
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector2d u = *cam.projectUndistorted(pts[i]);
    EXPECT_NEAR(u.x(), ideal[i].x, 1e-4);
    EXPECT_NEAR(u.y(), ideal[i].y, 1e-4);
    const Eigen::Vector2d n = cam.pixelToNormalized({distorted[i].x, distorted[i].y});
    EXPECT_LT((cam.distortNormalized(n) - Eigen::Vector2d((distorted[i].x - cam.cx) / cam.fx,
                                                          (distorted[i].y - cam.cy) / cam.fy))
                  .norm(),
              1e-12);
  }
  // Without distortion the two projections agree.
  PinholeCamera ideal_cam = cam;
  ideal_cam.distortion = {};
  for (const auto& p : pts)
    EXPECT_LT((*ideal_cam.project(p) - *ideal_cam.projectUndistorted(p)).norm(), 1e-12);
}

TEST(PinholeCamera, CentreAndPointsBehind) {
  const PinholeCamera cam = tiltedCamera();
  EXPECT_LT((cam.centre() - Eigen::Vector3d(40.0, -180.0, 520.0)).norm(), 1e-9);
  EXPECT_LT(cam.toCamera(cam.centre()).norm(), 1e-9);
  // A point behind the camera has no projection.
  const Eigen::Vector3d behind = cam.centre() - 100.0 * cam.R.row(2).transpose();
  EXPECT_FALSE(cam.project(behind));
  EXPECT_FALSE(cam.projectUndistorted(behind));
  EXPECT_TRUE(isRotation(cam.R));
  // Pixel origin at the centre of the top-left pixel: (0, 0) is inside, (-0.6, 0) is not.
  EXPECT_TRUE(cam.contains({0.0, 0.0}));
  EXPECT_FALSE(cam.contains({-0.6, 0.0}));
  EXPECT_FALSE(cam.contains({799.6, 10.0}));
}

TEST(PinholeCamera, DefaultCameraCoversTheWorkingArea) {
  const PinholeCamera cam = defaultTopDownCamera({1024, 768});
  EXPECT_NO_THROW(cam.check("default"));
  const auto centre = cam.intersectTable({511.5, 383.5});
  ASSERT_TRUE(centre);
  EXPECT_LT(centre->head<2>().norm(), 1e-6);
  const auto left = cam.intersectTable({-0.5, 383.5}), right = cam.intersectTable({1023.5, 383.5});
  const auto top = cam.intersectTable({511.5, -0.5}), bottom = cam.intersectTable({511.5, 767.5});
  const double width = (*right - *left).norm(), height = (*bottom - *top).norm();
  EXPECT_NEAR(width, 350.0, 12.0);  // ~350 mm (a little more with the barrel distortion)
  EXPECT_NEAR(height, 262.0, 10.0);
  EXPECT_GT(width, 280.0 + 20.0);  // the 280 x 220 mm working area fits with a margin
  EXPECT_GT(height, 220.0 + 20.0);
  // Image y runs along table -y (top of the image = far side of the table, +y).
  EXPECT_GT(top->y(), bottom->y());
  EXPECT_GT(right->x(), left->x());
  // Other sizes keep the horizontal field of view.
  const PinholeCamera small = defaultTopDownCamera({640, 480});
  const auto l2 = small.intersectTable({-0.5, 239.5}), r2 = small.intersectTable({639.5, 239.5});
  EXPECT_NEAR((*r2 - *l2).norm(), width, 0.5);
}

TEST(PinholeCamera, CheckNamesTheKey) {
  PinholeCamera cam = defaultTopDownCamera();
  cam.fx = -1.0;
  try {
    cam.check("cam.yaml", "left_");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration);
    EXPECT_NE(std::string(e.what()).find("left_camera_matrix"), std::string::npos);
  }
}

}  // namespace
}  // namespace fj::core
