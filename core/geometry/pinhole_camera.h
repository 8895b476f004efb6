// The pinhole camera of the platform: intrinsics, plumb_bob distortion and the pose of the camera
// relative to the table.
//
// Frames and units:
//   table frame   mm, z up, the table plane is z = 0 (origin and x/y axes fixed by the calibration)
//   camera frame  mm, OpenCV convention: x right, y down, z along the optical axis (forwards)
//   image         px, origin at the centre of the top-left pixel, x right, y down (as OpenCV)
// A table point X maps to the camera frame as X_cam = R * X + t.
// The distortion is OpenCV's / ROS's plumb_bob model (k1, k2, p1, p2, k3), applied to normalised
// coordinates (x, y) = (X_cam.x / X_cam.z, X_cam.y / X_cam.z).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace fj::core {

struct PlumbBob {
  double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;
  bool isZero() const { return k1 == 0.0 && k2 == 0.0 && p1 == 0.0 && p2 == 0.0 && k3 == 0.0; }
};

// A ray in the table frame: origin (the camera centre, mm) and unit direction.
struct Ray {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d at(double s) const { return origin + s * direction; }
};

struct PinholeCamera {
  cv::Size image_size;        // px
  double fx = 1.0, fy = 1.0;  // focal lengths, px
  double cx = 0.0, cy = 0.0;  // principal point, px (image convention above)
  PlumbBob distortion;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // rotation table -> camera
  Eigen::Vector3d t = Eigen::Vector3d::Zero();      // translation table -> camera, mm

  // The intrinsic matrix [fx 0 cx; 0 fy cy; 0 0 1].
  Eigen::Matrix3d K() const;
  // OpenCV forms of K and of the distortion (k1 k2 p1 p2 k3), for cv::projectPoints and friends.
  cv::Matx33d cameraMatrixCv() const;
  cv::Matx<double, 1, 5> distCoeffsCv() const;
  // The 4x4 transform table -> camera.
  Eigen::Matrix4d tableToCamera() const;
  void setTableToCamera(const Eigen::Matrix4d& T);

  // Camera centre in the table frame, mm (= -R^T t).
  Eigen::Vector3d centre() const { return -R.transpose() * t; }
  Eigen::Vector3d toCamera(const Eigen::Vector3d& p_table) const { return R * p_table + t; }

  // Image px of a table point (mm), with distortion. nullopt when the point is not in front of the
  // camera (camera-frame z <= 1e-9 mm). Points outside the image are projected all the same.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& p_table) const;
  // The same without distortion (the ideal pinhole image of the point).
  std::optional<Eigen::Vector2d> projectUndistorted(const Eigen::Vector3d& p_table) const;

  // plumb_bob on normalised coordinates, and its inverse (Newton iteration to 1e-14, as exact as
  // double allows within the image; for points far outside the image the model may not be
  // invertible and the nearest solution is returned).
  Eigen::Vector2d distortNormalized(const Eigen::Vector2d& xy) const;
  Eigen::Vector2d undistortNormalized(const Eigen::Vector2d& xy_distorted) const;

  // Normalised undistorted coordinates of an image px (the inverse of the distorted projection).
  Eigen::Vector2d pixelToNormalized(const Eigen::Vector2d& px) const;

  // The ray through an image px (distorted image, as the camera delivers it), in the table frame.
  Ray backProject(const Eigen::Vector2d& px) const;
  // The ray through a px of the ideal (undistorted) image.
  Ray backProjectUndistorted(const Eigen::Vector2d& px) const;

  // Where the ray through `px` meets the table plane z = `height_mm`; nullopt when it does not
  // (ray parallel to the plane or pointing away from it).
  std::optional<Eigen::Vector3d> intersectTable(const Eigen::Vector2d& px,
                                                double height_mm = 0.0) const;

  bool contains(const Eigen::Vector2d& px) const {
    return px.x() >= -0.5 && px.y() >= -0.5 && px.x() < image_size.width - 0.5 &&
           px.y() < image_size.height - 0.5;
  }

  // Validates the intrinsics and the pose: positive image size and focal lengths, principal point
  // inside the image, finite numbers, orthonormal R with det +1. Throws
  // Error(InvalidCalibration, subject, "<key_prefix>...: why") naming the offending key.
  void check(const std::string& subject, const std::string& key_prefix = "") const;

  // A camera at `eye` (table mm) looking at `target`, with image x roughly along `right_hint` (a
  // table-frame direction, need not be orthogonal to the viewing direction).
  static PinholeCamera lookAt(cv::Size size, double fx, double fy, double cx, double cy,
                              const PlumbBob& distortion, const Eigen::Vector3d& eye,
                              const Eigen::Vector3d& target, const Eigen::Vector3d& right_hint);
};

// The default camera for single synthetic images: straight down from 600 mm onto the table origin
// (the centre of the 280 x 220 mm working area), image x along table +x, image y along table -y,
// mild barrel distortion. At 1024 px width it covers 350 mm of the table (1755 px focal length);
// other sizes keep that horizontal field of view (f = 600 * width / 350, principal point at the
// image centre), so the vertical coverage follows the aspect ratio (262 mm at 1024x768).
PinholeCamera defaultTopDownCamera(cv::Size size = {1024, 768});

// Rotation helpers. `orthonormalityError` is the largest |(R^T R - I)_ij|.
double orthonormalityError(const Eigen::Matrix3d& R);
bool isRotation(const Eigen::Matrix3d& R, double tolerance = 1e-6);

}  // namespace fj::core
