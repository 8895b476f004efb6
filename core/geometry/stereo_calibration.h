// The calibration of the stereo camera over the table: THE calibration file of the project
// (`fingerjoint-cli calibrate` writes it, the stereo pipeline and the synthetic generator read it).
//
// File format: OpenCV YAML (cv::FileStorage, "%YAML:1.0" header), written atomically. Keys:
//   calibration_format     string "fingerjoint_stereo_calibration" (identifies the schema)
//   format_version         int 1
//   left_image_width       int, px        \  size of the left camera's images
//   left_image_height      int, px        /
//   left_camera_matrix     3x3 double     [fx 0 cx; 0 fy cy; 0 0 1], px; fx, fy > 0, zero skew,
//                                         principal point inside the image
//   left_distortion_model  string "plumb_bob"
//   left_distortion_coefficients  1x5 double (k1 k2 p1 p2 k3, OpenCV order; 5x1 is accepted)
//   right_image_width, right_image_height, right_camera_matrix, right_distortion_model,
//   right_distortion_coefficients         the same for the right camera (same image size)
//   R                      3x3 double     rotation left camera -> right camera
//   T                      3x1 double, mm translation left camera -> right camera:
//                                         X_right = R * X_left + T (as cv::stereoCalibrate gives)
//   table_to_left          4x4 double     rigid transform table frame -> left camera frame (mm):
//                                         X_left = table_to_left * [X_table; 1]
//   table_to_robot         4x4 double     rigid transform table frame -> robot base frame (mm)
//   rms_left_px, rms_right_px, rms_stereo_px   optional double, reprojection RMS of the
//                                         calibration, px (absent when unknown)
// Frames: table frame mm with z up and the table plane at z = 0; camera frames in the OpenCV
// convention (x right, y down, z forwards), mm; robot base frame mm. 4x4 transforms have the
// bottom row [0 0 0 1] and an orthonormal rotation block with determinant +1 (tolerance 1e-6).
// Unknown keys are ignored (so later versions may add keys without breaking older readers).
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "geometry/pinhole_camera.h"

namespace fj::core {

inline constexpr const char* kStereoCalibrationFormat = "fingerjoint_stereo_calibration";
inline constexpr int kStereoCalibrationVersion = 1;

struct StereoCalibration {
  // Both cameras with their poses relative to the table: left.tableToCamera() == table_to_left
  // and right.tableToCamera() == [R T] * table_to_left. Use fromCameras() or updateCameraPoses()
  // to keep them consistent.
  PinholeCamera left, right;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // left camera -> right camera
  Eigen::Vector3d T = Eigen::Vector3d::Zero();      // mm, X_right = R X_left + T
  Eigen::Matrix4d table_to_left = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d table_to_robot = Eigen::Matrix4d::Identity();
  std::optional<double> rms_left_px, rms_right_px, rms_stereo_px;

  // Builds the calibration from two posed cameras (R, T and table_to_left derived from the poses).
  static StereoCalibration fromCameras(const PinholeCamera& left, const PinholeCamera& right,
                                       const Eigen::Matrix4d& table_to_robot);
  // Sets the poses of `left` and `right` from table_to_left, R and T.
  void updateCameraPoses();

  // Baseline length, mm (|T|).
  double baselineMm() const { return T.norm(); }

  // Everything load() validates, on the object itself. Throws Error(InvalidCalibration, subject,
  // "key '...': why").
  void check(const std::string& subject) const;

  // The YAML text (cv::FileStorage MEMORY mode).
  std::string toYaml() const;
  // Parses and validates YAML text; `subject` (usually the file name) is named in errors.
  // Throws Error(InvalidCalibration, subject, "key '<key>': <why>") for missing keys, wrong matrix
  // sizes, non-positive focal lengths, principal points outside the image, non-orthonormal
  // rotations, image sizes that differ between the cameras and non-finite numbers, and for text
  // that is not OpenCV YAML at all.
  static StereoCalibration fromYaml(const std::string& text, const std::string& subject);

  // Writes toYaml() atomically. Throws Error(WriteFailed).
  void save(const std::filesystem::path& path) const;
  // Reads and validates a file. Throws Error(FileNotFound / FileUnreadable) or
  // Error(InvalidCalibration), naming the path.
  static StereoCalibration load(const std::filesystem::path& path);
};

// What makes a 4x4 matrix fail as a rigid transform, for callers that word the message
// themselves (the GUI names the cell). Checked in this order: finite entries, bottom row
// [0 0 0 1] (exactly), rotation block orthonormal within kRigidRotationTolerance (largest
// |R^T R - I| entry), determinant +1 (not a reflection).
inline constexpr double kRigidRotationTolerance = 1e-6;
struct RigidTransformIssue {
  enum class Kind { None, NonFinite, BottomRow, NotOrthonormal, Reflection };
  Kind kind = Kind::None;
  int row = -1, col = -1;  // NonFinite, BottomRow: the first offending entry (row-major)
  double value = 0.0;      // NotOrthonormal: the largest |R^T R - I| entry; Reflection: det R
  bool ok() const { return kind == Kind::None; }
};
RigidTransformIssue rigidTransformIssue(const Eigen::Matrix4d& T);

// T applied to the point p (mm): R p + t.
inline Eigen::Vector3d transformPoint(const Eigen::Matrix4d& T, const Eigen::Vector3d& p) {
  return T.topLeftCorner<3, 3>() * p + T.topRightCorner<3, 1>();
}

// Checks a 4x4 rigid transform; throws Error(InvalidCalibration, subject, "key '<key>': why").
void checkRigidTransform(const Eigen::Matrix4d& T, const std::string& subject,
                         const std::string& key);

// The rigid transform nearest to T for values typed or printed with few digits: the rotation
// block replaced by the nearest rotation (SVD, Frobenius norm), the translation kept, the bottom
// row [0 0 0 1]. Nothing when T has a non-finite entry or its rotation block is not nearly a
// rotation (largest |R^T R - I| entry above `max_error`, or determinant <= 0): such a matrix is a
// mistake to be fixed, not rounding to be removed.
std::optional<Eigen::Matrix4d> nearestRigidTransform(const Eigen::Matrix4d& T,
                                                     double max_error = 1e-2);

}  // namespace fj::core
