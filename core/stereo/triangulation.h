// Two-view triangulation of one point seen by two calibrated pinhole cameras (with or without
// distortion): linear (DLT) triangulation on undistorted normalised coordinates, then a
// Gauss-Newton refinement of the reprojection error in image px through the full camera model.
// All 3D positions are in the table frame (mm), as the cameras' poses are.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string_view>

#include "geometry/pinhole_camera.h"

namespace fj::core {

enum class TriangulationFailure {
  None,
  BehindCamera,  // the solution lies behind (or at) one of the cameras
  Degenerate,    // the rays are (nearly) parallel: too little parallax to fix the depth
  NotFinite      // numbers went non-finite (bad input px)
};
std::string_view toString(TriangulationFailure f);

struct TriangulationOptions {
  int max_iterations = 10;        // Gauss-Newton steps
  double min_parallax_deg = 1.0;  // smaller angles between the two rays are Degenerate
};

struct Triangulation {
  TriangulationFailure failure = TriangulationFailure::None;
  bool ok() const { return failure == TriangulationFailure::None; }
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   // table mm (refined)
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();  // table mm (DLT, before refinement)
  double reprojection_a_px = 0.0;                    // |project_a(point) - pa| after refinement, px
  double reprojection_b_px = 0.0;
  double parallax_deg = 0.0;  // angle between the two rays through pa and pb
  int iterations = 0;
};

// Triangulates the point seen at `pa` (image px of camera `a`) and `pb` (camera `b`). The image
// px are those of the images each camera model describes (distorted for raw cameras, ideal for
// rectified ones).
Triangulation triangulate(const PinholeCamera& a, const Eigen::Vector2d& pa, const PinholeCamera& b,
                          const Eigen::Vector2d& pb, const TriangulationOptions& options = {});

// The DLT solution alone (table mm); nullopt when the homogeneous solution is at infinity.
std::optional<Eigen::Vector3d> triangulateLinear(const PinholeCamera& a, const Eigen::Vector2d& pa,
                                                 const PinholeCamera& b, const Eigen::Vector2d& pb);

// Disagreement with the epipolar constraint, px: the distance of the ideal (undistorted) image
// point of `pb` from the epipolar line of `pa` in camera b's ideal image, and vice versa,
// averaged. For rectified cameras this is |y_a - y_b| (horizontal rig).
double epipolarDistancePx(const PinholeCamera& a, const Eigen::Vector2d& pa, const PinholeCamera& b,
                          const Eigen::Vector2d& pb);

// Image px of a table point with the Jacobian d(px)/d(point) (2x3), through the full model.
// nullopt behind the camera.
std::optional<Eigen::Vector2d> projectWithJacobian(const PinholeCamera& camera,
                                                   const Eigen::Vector3d& p_table,
                                                   Eigen::Matrix<double, 2, 3>* jacobian);

}  // namespace fj::core
