#include "stereo/triangulation.h"

#include <gtest/gtest.h>

#include <random>

#include "stereo/rectification.h"

namespace fj::core {
namespace {

StereoCalibration rig() {
  const cv::Size size(1024, 768);
  const PlumbBob dl{-0.08, 0.06, 0.00045, -0.00031, -0.012};
  const PlumbBob dr{-0.079, 0.057, -0.00028, 0.00052, -0.01};
  const PinholeCamera left = PinholeCamera::lookAt(size, 1536, 1536.9, 514.7, 381.4, dl,
                                                   {-60, 0, 600}, {-28, 0, 0}, {1, 0, 0});
  const PinholeCamera right = PinholeCamera::lookAt(size, 1531.7, 1532.6, 508.9, 385.2, dr,
                                                    {60, 0.8, 600}, {28, 0, 0}, {1, 0.002, 0});
  return StereoCalibration::fromCameras(left, right, Eigen::Matrix4d::Identity());
}

TEST(Triangulation, RecoversExactPointsThroughDistortion) {
  const StereoCalibration c = rig();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-130, 130), y(-100, 100), z(0, 40);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const Triangulation t = triangulate(c.left, *c.left.project(p), c.right, *c.right.project(p));
    ASSERT_TRUE(t.ok());
    EXPECT_LT((t.point - p).norm(), 1e-6);
    EXPECT_LT(t.reprojection_a_px, 1e-6);
    EXPECT_GT(t.parallax_deg, 5.0);
  }
}

}  // namespace
}  // namespace fj::core
