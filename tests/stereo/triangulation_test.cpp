#include "stereo/triangulation.h"

#include <gtest/gtest.h>

#include <random>

#include "stereo/rectification.h"
#include "test_scenes.h"

namespace fj::core {
namespace {

TEST(Triangulation, RecoversExactPointsThroughDistortion) {
  const StereoCalibration c = test::testRig({1024, 768});
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-130, 130), y(-100, 100), z(0, 40);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(x(rng), y(rng), z(rng));
    const Triangulation t = triangulate(c.left, *c.left.project(p), c.right, *c.right.project(p));
    ASSERT_TRUE(t.ok());
    EXPECT_LT((t.point - p).norm(), 1e-6);
    EXPECT_LT((t.linear - p).norm(), 1e-6);
    EXPECT_LT(t.reprojection_a_px, 1e-6);
    EXPECT_LT(t.reprojection_b_px, 1e-6);
    EXPECT_GT(t.parallax_deg, 5.0);
  }
}

TEST(Triangulation, GaussNewtonMinimisesTheReprojectionError) {
  const StereoCalibration c = test::testRig({1024, 768});
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  double linear_cost = 0.0, refined_cost = 0.0;
  // First-order error propagation: with 1 px noise per coordinate the point's covariance is
  // (J^T J)^-1 (J stacks both projections' Jacobians), so its expected squared error is the trace.
  double squared_error = 0.0, expected_squared_error = 0.0;
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d p(-50 + i, 30 - 0.5 * i, 10);
    const Eigen::Vector2d a = *c.left.project(p) + Eigen::Vector2d(noise(rng), noise(rng));
    const Eigen::Vector2d b = *c.right.project(p) + Eigen::Vector2d(noise(rng), noise(rng));
    const Triangulation t = triangulate(c.left, a, c.right, b);
    ASSERT_TRUE(t.ok());
    auto cost = [&](const Eigen::Vector3d& X) {
      return (*c.left.project(X) - a).squaredNorm() + (*c.right.project(X) - b).squaredNorm();
    };
    linear_cost += cost(t.linear);
    refined_cost += cost(t.point);
    EXPECT_LE(cost(t.point), cost(t.linear) + 1e-9);
    // A stationary point: no small step lowers the cost.
    for (int k = 0; k < 3; ++k)
      for (double h : {-1e-3, 1e-3}) {
        Eigen::Vector3d X = t.point;
        X(k) += h;
        EXPECT_GE(cost(X), cost(t.point) - 1e-9);
      }
    Eigen::Matrix<double, 2, 3> Ja, Jb;
    ASSERT_TRUE(projectWithJacobian(c.left, p, &Ja));
    ASSERT_TRUE(projectWithJacobian(c.right, p, &Jb));
    const Eigen::Matrix3d JtJ = Ja.transpose() * Ja + Jb.transpose() * Jb;
    const double trace = JtJ.inverse().trace();
    const double e2 = (t.point - p).squaredNorm();
    EXPECT_LT(e2, 25.0 * trace) << "point " << i;  // within 5 sigma
    squared_error += e2;
    expected_squared_error += trace;
  }
  EXPECT_LT(refined_cost, linear_cost);
  // The errors are as large as the noise makes them, no larger (chi-square with 300 degrees of
  // freedom: 1.5 times its mean is six standard deviations away).
  EXPECT_LT(squared_error, 1.5 * expected_squared_error);
  EXPECT_GT(squared_error, 0.5 * expected_squared_error);
}

TEST(Triangulation, JacobianMatchesFiniteDifferences) {
  const StereoCalibration c = test::testRig({1024, 768});
  const Eigen::Vector3d p(80, -60, 12);
  Eigen::Matrix<double, 2, 3> J;
  const auto q = projectWithJacobian(c.left, p, &J);
  ASSERT_TRUE(q);
  EXPECT_LT((*q - *c.left.project(p)).norm(), 1e-9);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d h = Eigen::Vector3d::Zero();
    h(k) = 1e-4;
    const Eigen::Vector2d fd = (*c.left.project(p + h) - *c.left.project(p - h)) / 2e-4;
    EXPECT_LT((fd - J.col(k)).norm(), 1e-5) << k;
  }
}

TEST(Triangulation, DegenerateGeometryIsReportedNotGuessed) {
  const StereoCalibration c = test::testRig({1024, 768});
  // A point far away along the viewing direction: the rays are nearly parallel.
  const Eigen::Vector3d far(0, 0, -200000.0);
  const Triangulation t = triangulate(c.left, *c.left.project(far), c.right, *c.right.project(far));
  EXPECT_EQ(t.failure, TriangulationFailure::Degenerate);
  EXPECT_LT(t.parallax_deg, 1.0);

  // The same px in both images of a pair looking in parallel: rays parallel, point at infinity.
  PinholeCamera a = c.left, b = c.left;
  b.t += Eigen::Vector3d(-120, 0, 0);
  const Triangulation same = triangulate(a, {500, 380}, b, {500, 380});
  EXPECT_EQ(same.failure, TriangulationFailure::Degenerate);

  // Rays that diverge and so meet behind the cameras (disparity of the wrong sign). Merely
  // swapping the two px of a point is not enough with this converging rig (the rays stay almost
  // parallel and meet metres below the table: degenerate); 150 px further out, they diverge by
  // about 10 degrees.
  const Eigen::Vector3d p(0, 0, 10);
  const Eigen::Vector2d pl = *c.left.project(p), pr = *c.right.project(p);
  const Triangulation behind =
      triangulate(c.left, pr - Eigen::Vector2d(150, 0), c.right, pl + Eigen::Vector2d(150, 0));
  EXPECT_GT(behind.parallax_deg, 5.0);
  EXPECT_FALSE(behind.ok());
  EXPECT_EQ(toString(behind.failure), "behind_camera");

  const Triangulation nan = triangulate(c.left, {std::nan(""), 1.0}, c.right, {1.0, 1.0});
  EXPECT_EQ(nan.failure, TriangulationFailure::NotFinite);
}

TEST(Triangulation, EpipolarDistanceIsTheRowDifferenceOfRectifiedImages) {
  const StereoCalibration c = test::testRig({1024, 768});
  const StereoRectification r = StereoRectification::compute(c);
  const Eigen::Vector3d p(20, 15, 8);
  const Eigen::Vector2d a = *r.left.project(p), b = *r.right.project(p);
  EXPECT_NEAR(a.y(), b.y(), 1e-9);
  EXPECT_LT(epipolarDistancePx(r.left, a, r.right, b), 1e-9);
  EXPECT_NEAR(epipolarDistancePx(r.left, a, r.right, b + Eigen::Vector2d(7.0, 2.5)), 2.5, 1e-6);
  // Raw cameras: zero for a true correspondence, growing with a vertical offset.
  const Eigen::Vector2d ra = *c.left.project(p), rb = *c.right.project(p);
  EXPECT_LT(epipolarDistancePx(c.left, ra, c.right, rb), 1e-6);
  EXPECT_GT(epipolarDistancePx(c.left, ra, c.right, rb + Eigen::Vector2d(0, 3)), 2.5);
}

}  // namespace
}  // namespace fj::core
