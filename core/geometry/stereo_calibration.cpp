#include "geometry/stereo_calibration.h"

#include <Eigen/SVD>
#include <cmath>
#include <opencv2/core/persistence.hpp>
#include <vector>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "geometry/calibration_errors.h"

namespace fj::core {
namespace {

using calibration_file::fail;
using calibration_file::num;

cv::Mat toCv(const Eigen::MatrixXd& m) {
  cv::Mat out(static_cast<int>(m.rows()), static_cast<int>(m.cols()), CV_64F);
  for (int r = 0; r < out.rows; ++r)
    for (int c = 0; c < out.cols; ++c) out.at<double>(r, c) = m(r, c);
  return out;
}

// Reads a matrix key of exactly rows x cols (or cols x rows when `allow_transposed`), finite.
Eigen::MatrixXd readMatrix(const cv::FileStorage& fs, const std::string& subject,
                           const std::string& key, int rows, int cols,
                           bool allow_transposed = false) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) fail(subject, key, "is missing");
  if (!node.isMap())
    fail(subject, key,
         "must be an !!opencv-matrix (" + std::to_string(rows) + "x" + std::to_string(cols) +
             "), found a " + (node.isSeq() ? "sequence" : "scalar"));
  cv::Mat m;
  try {
    node >> m;
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty())
    fail(subject, key, "is not a readable !!opencv-matrix (needs rows, cols, dt and data)");
  if (m.channels() != 1) fail(subject, key, "must have one channel");
  const bool ok =
      (m.rows == rows && m.cols == cols) || (allow_transposed && m.rows == cols && m.cols == rows);
  if (!ok)
    fail(subject, key,
         "must be a " + std::to_string(rows) + "x" + std::to_string(cols) + " matrix, found " +
             std::to_string(m.rows) + "x" + std::to_string(m.cols));
  cv::Mat d;
  m.convertTo(d, CV_64F);
  if (d.rows != rows) d = d.t();
  Eigen::MatrixXd out(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double v = d.at<double>(r, c);
      if (!std::isfinite(v))
        fail(subject, key,
             "contains a non-finite number at row " + std::to_string(r) + ", column " +
                 std::to_string(c));
      out(r, c) = v;
    }
  return out;
}

int readInt(const cv::FileStorage& fs, const std::string& subject, const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) fail(subject, key, "is missing");
  if (!node.isInt()) fail(subject, key, "must be an integer");
  return static_cast<int>(node);
}

std::string readString(const cv::FileStorage& fs, const std::string& subject,
                       const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) fail(subject, key, "is missing");
  if (!node.isString()) fail(subject, key, "must be a string");
  return static_cast<std::string>(node);
}

std::optional<double> readOptionalReal(const cv::FileStorage& fs, const std::string& subject,
                                       const std::string& key) {
  const cv::FileNode node = fs[key];
  if (node.empty() || node.isNone()) return std::nullopt;
  if (!node.isReal() && !node.isInt()) fail(subject, key, "must be a number");
  const double v = static_cast<double>(node);
  if (!std::isfinite(v)) fail(subject, key, "must be finite");
  if (v < 0.0) fail(subject, key, "must not be negative, is " + num(v));
  return v;
}

RigidTransformIssue rotationIssue(const Eigen::Matrix3d& R) {
  RigidTransformIssue issue;
  const double err = orthonormalityError(R);
  if (err > kRigidRotationTolerance) {
    issue.kind = RigidTransformIssue::Kind::NotOrthonormal;
    issue.value = err;
  } else if (R.determinant() <= 0.0) {
    issue.kind = RigidTransformIssue::Kind::Reflection;
    issue.value = R.determinant();
  }
  return issue;
}

// The message of checkRotation and checkRigidTransform.
[[noreturn]] void failIssue(const RigidTransformIssue& issue, const std::string& subject,
                            const std::string& key) {
  switch (issue.kind) {
    case RigidTransformIssue::Kind::NonFinite:
      fail(subject, key, "contains a non-finite number");
    case RigidTransformIssue::Kind::BottomRow:
      fail(subject, key, "bottom row must be [0 0 0 1]");
    case RigidTransformIssue::Kind::NotOrthonormal:
      fail(subject, key,
           "rotation is not orthonormal (largest |R^T R - I| entry " + num(issue.value) + ")");
    case RigidTransformIssue::Kind::Reflection:
    case RigidTransformIssue::Kind::None:
      break;
  }
  fail(subject, key, "rotation has determinant " + num(issue.value) + " (a reflection)");
}

void checkRotation(const Eigen::Matrix3d& R, const std::string& subject, const std::string& key) {
  if (!R.allFinite()) fail(subject, key, "contains a non-finite number");
  const RigidTransformIssue issue = rotationIssue(R);
  if (!issue.ok()) failIssue(issue, subject, key);
}

// The distance between the two cameras: from 1 mm (two lenses of one stereo module) to 10 m. A
// shorter one cannot triangulate anything at table distance (the same camera twice, say).
void checkBaseline(const Eigen::Vector3d& T, const std::string& subject) {
  const double b = T.norm();
  if (!(b >= 1.0 && b <= 10000.0))
    fail(subject, "T",
         "baseline " + num(b) + " mm is implausible (expected 1 mm to 10 m between the cameras)");
}

PinholeCamera readCamera(const cv::FileStorage& fs, const std::string& subject,
                         const std::string& prefix) {
  PinholeCamera cam;
  cam.image_size.width = readInt(fs, subject, prefix + "image_width");
  cam.image_size.height = readInt(fs, subject, prefix + "image_height");
  if (cam.image_size.width <= 0)
    fail(subject, prefix + "image_width", "must be positive, is " + num(cam.image_size.width));
  if (cam.image_size.height <= 0)
    fail(subject, prefix + "image_height", "must be positive, is " + num(cam.image_size.height));
  const Eigen::MatrixXd K = readMatrix(fs, subject, prefix + "camera_matrix", 3, 3);
  if (K(0, 1) != 0.0 || K(1, 0) != 0.0 || K(2, 0) != 0.0 || K(2, 1) != 0.0 || K(2, 2) != 1.0)
    fail(subject, prefix + "camera_matrix", "must have the form [fx 0 cx; 0 fy cy; 0 0 1]");
  cam.fx = K(0, 0);
  cam.fy = K(1, 1);
  cam.cx = K(0, 2);
  cam.cy = K(1, 2);
  const std::string model = readString(fs, subject, prefix + "distortion_model");
  if (model != "plumb_bob")
    fail(subject, prefix + "distortion_model", "must be \"plumb_bob\", is \"" + model + "\"");
  const Eigen::MatrixXd D = readMatrix(fs, subject, prefix + "distortion_coefficients", 1, 5, true);
  cam.distortion = {D(0, 0), D(0, 1), D(0, 2), D(0, 3), D(0, 4)};
  cam.check(subject, prefix);  // focal lengths, principal point (the pose is set later)
  return cam;
}

void writeCamera(cv::FileStorage& fs, const PinholeCamera& cam, const std::string& prefix) {
  fs << prefix + "image_width" << cam.image_size.width;
  fs << prefix + "image_height" << cam.image_size.height;
  fs << prefix + "camera_matrix" << cv::Mat(cam.cameraMatrixCv());
  fs << prefix + "distortion_model"
     << "plumb_bob";
  fs << prefix + "distortion_coefficients" << cv::Mat(cam.distCoeffsCv());
}

}  // namespace

RigidTransformIssue rigidTransformIssue(const Eigen::Matrix4d& T) {
  RigidTransformIssue issue;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      if (!std::isfinite(T(r, c))) {
        issue.kind = RigidTransformIssue::Kind::NonFinite;
        issue.row = r;
        issue.col = c;
        return issue;
      }
  for (int c = 0; c < 4; ++c)
    if (T(3, c) != (c == 3 ? 1.0 : 0.0)) {
      issue.kind = RigidTransformIssue::Kind::BottomRow;
      issue.row = 3;
      issue.col = c;
      return issue;
    }
  return rotationIssue(T.topLeftCorner<3, 3>());
}

void checkRigidTransform(const Eigen::Matrix4d& T, const std::string& subject,
                         const std::string& key) {
  const RigidTransformIssue issue = rigidTransformIssue(T);
  if (!issue.ok()) failIssue(issue, subject, key);
}

std::optional<Eigen::Matrix4d> nearestRigidTransform(const Eigen::Matrix4d& T, double max_error) {
  if (!T.allFinite()) return std::nullopt;
  const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
  if (orthonormalityError(R) > max_error || R.determinant() <= 0.0) return std::nullopt;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(R, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix4d out = Eigen::Matrix4d::Identity();
  // det R > 0 and R close to a rotation: U V^T is a rotation (no sign flip needed).
  out.topLeftCorner<3, 3>() = svd.matrixU() * svd.matrixV().transpose();
  out.topRightCorner<3, 1>() = T.topRightCorner<3, 1>();
  return out;
}

StereoCalibration StereoCalibration::fromCameras(const PinholeCamera& left,
                                                 const PinholeCamera& right,
                                                 const Eigen::Matrix4d& table_to_robot) {
  StereoCalibration c;
  c.left = left;
  c.right = right;
  c.table_to_left = left.tableToCamera();
  c.R = right.R * left.R.transpose();
  c.T = right.t - c.R * left.t;
  c.table_to_robot = table_to_robot;
  return c;
}

void StereoCalibration::updateCameraPoses() {
  left.setTableToCamera(table_to_left);
  right.R = R * left.R;
  right.t = R * left.t + T;
}

void StereoCalibration::check(const std::string& subject) const {
  left.check(subject, "left_");
  right.check(subject, "right_");
  if (right.image_size != left.image_size)
    fail(subject, "right_image_width",
         "image size " + num(right.image_size.width) + "x" + num(right.image_size.height) +
             " differs from the left camera's " + num(left.image_size.width) + "x" +
             num(left.image_size.height));
  checkRotation(R, subject, "R");
  if (!T.allFinite()) fail(subject, "T", "contains a non-finite number");
  checkBaseline(T, subject);
  checkRigidTransform(table_to_left, subject, "table_to_left");
  checkRigidTransform(table_to_robot, subject, "table_to_robot");
}

std::string StereoCalibration::toYaml() const {
  cv::FileStorage fs(
      ".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs << "calibration_format" << kStereoCalibrationFormat;
  fs << "format_version" << kStereoCalibrationVersion;
  writeCamera(fs, left, "left_");
  writeCamera(fs, right, "right_");
  fs << "R" << toCv(R);
  fs << "T" << toCv(T);
  fs << "table_to_left" << toCv(table_to_left);
  fs << "table_to_robot" << toCv(table_to_robot);
  if (rms_left_px) fs << "rms_left_px" << *rms_left_px;
  if (rms_right_px) fs << "rms_right_px" << *rms_right_px;
  if (rms_stereo_px) fs << "rms_stereo_px" << *rms_stereo_px;
  return fs.releaseAndGetString();
}

StereoCalibration StereoCalibration::fromYaml(const std::string& raw, const std::string& subject) {
  if (raw.find_first_not_of(" \t\r\n") == std::string::npos)
    throw Error(ErrorCode::InvalidCalibration, subject, "file is empty");
  const std::string text = preparedYaml(raw, ErrorCode::InvalidCalibration, subject);
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::InvalidCalibration, subject,
                std::string("not a readable OpenCV YAML file: ") + e.err);
  }
  if (!fs.isOpened())
    throw Error(ErrorCode::InvalidCalibration, subject, "not a readable OpenCV YAML file");
  const std::string format = readString(fs, subject, "calibration_format");
  if (format != kStereoCalibrationFormat)
    fail(subject, "calibration_format",
         "is \"" + format + "\", expected \"" + kStereoCalibrationFormat + "\"");
  const int version = readInt(fs, subject, "format_version");
  if (version != kStereoCalibrationVersion)
    fail(subject, "format_version",
         "version " + std::to_string(version) + " is not supported (this build reads " +
             std::to_string(kStereoCalibrationVersion) + ")");

  StereoCalibration c;
  c.left = readCamera(fs, subject, "left_");
  c.right = readCamera(fs, subject, "right_");
  if (c.right.image_size != c.left.image_size)
    fail(subject, "right_image_width",
         "image size " + num(c.right.image_size.width) + "x" + num(c.right.image_size.height) +
             " differs from the left camera's " + num(c.left.image_size.width) + "x" +
             num(c.left.image_size.height));
  c.R = readMatrix(fs, subject, "R", 3, 3);
  checkRotation(c.R, subject, "R");
  c.T = readMatrix(fs, subject, "T", 3, 1, true);
  checkBaseline(c.T, subject);
  c.table_to_left = readMatrix(fs, subject, "table_to_left", 4, 4);
  checkRigidTransform(c.table_to_left, subject, "table_to_left");
  c.table_to_robot = readMatrix(fs, subject, "table_to_robot", 4, 4);
  checkRigidTransform(c.table_to_robot, subject, "table_to_robot");
  c.rms_left_px = readOptionalReal(fs, subject, "rms_left_px");
  c.rms_right_px = readOptionalReal(fs, subject, "rms_right_px");
  c.rms_stereo_px = readOptionalReal(fs, subject, "rms_stereo_px");
  c.updateCameraPoses();
  c.check(subject);
  return c;
}

void StereoCalibration::save(const std::filesystem::path& path) const {
  writeFileAtomically(path, toYaml());
}

StereoCalibration StereoCalibration::load(const std::filesystem::path& path) {
  return fromYaml(readFile(path), path.string());
}

}  // namespace fj::core
