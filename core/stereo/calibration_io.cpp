#include "stereo/calibration_io.h"

#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core/persistence.hpp>
#include <sstream>
#include <vector>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "geometry/calibration_errors.h"
#include "stereo/rectification.h"

namespace fj::core {
namespace {

using calibration_file::fail;
using calibration_file::num;

Eigen::Matrix3d rotationOf(const RosCameraInfo& info, const std::string& subject) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i)
    R(i / 3, i % 3) = info.rectification_matrix[static_cast<std::size_t>(i)];
  if (!isRotation(R, 1e-6))
    fail(subject, "rectification_matrix",
         "is not a rotation (|R^T R - I| = " + num(orthonormalityError(R)) +
             ", det = " + num(R.determinant()) + ")");
  return R;
}

Eigen::Matrix<double, 3, 4> projectionOf(const RosCameraInfo& info, const std::string& subject) {
  Eigen::Matrix<double, 3, 4> P;
  for (int i = 0; i < 12; ++i)
    P(i / 4, i % 4) = info.projection_matrix[static_cast<std::size_t>(i)];
  if (P(0, 1) != 0.0 || P(1, 0) != 0.0 || P(2, 0) != 0.0 || P(2, 1) != 0.0 || P(2, 2) != 1.0 ||
      P(2, 3) != 0.0)
    fail(subject, "projection_matrix", "must have the form [fx' 0 cx' Tx; 0 fy' cy' Ty; 0 0 1 0]");
  if (!(P(0, 0) > 0.0) || !(P(1, 1) > 0.0))
    fail(subject, "projection_matrix", "focal lengths must be positive");
  return P;
}

// The baselines a camera_info pair may give: a table-top stereo camera's lies well within this
// (the paper's Bumblebee2: 120 mm). Outside it the file's unit is wrong, most likely mm for m.
constexpr double kRosMinBaselineMm = 1.0, kRosMaxBaselineMm = 2000.0;

bool near(double a, double b, double tol) {
  return std::abs(a - b) <= tol * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

std::pair<RosCameraInfo, RosCameraInfo> rectifiedRosCameraInfoPair(
    const StereoCalibration& calibration, const std::string& left_name,
    const std::string& right_name) {
  const StereoRectification rect = StereoRectification::compute(calibration);
  RosCameraInfo l = toRosCameraInfo(calibration.left, left_name);
  RosCameraInfo r = toRosCameraInfo(calibration.right, right_name);
  for (int i = 0; i < 9; ++i) {
    l.rectification_matrix[static_cast<std::size_t>(i)] = rect.R1(i / 3, i % 3);
    r.rectification_matrix[static_cast<std::size_t>(i)] = rect.R2(i / 3, i % 3);
  }
  for (int i = 0; i < 12; ++i) {
    // The translation column (-fx' * baseline) in metres, as ROS has it.
    const double unit = i % 4 == 3 ? kRosMetresPerMm : 1.0;
    l.projection_matrix[static_cast<std::size_t>(i)] = unit * rect.P1(i / 4, i % 4);
    r.projection_matrix[static_cast<std::size_t>(i)] = unit * rect.P2(i / 4, i % 4);
  }
  return {l, r};
}

std::pair<std::filesystem::path, std::filesystem::path> saveRosCameraInfoPair(
    const StereoCalibration& calibration, const std::filesystem::path& dir,
    const std::string& left_name, const std::string& right_name) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw Error(ErrorCode::WriteFailed, dir.string(), "cannot create folder: " + ec.message());
  const auto [l, r] = rectifiedRosCameraInfoPair(calibration, left_name, right_name);
  const std::filesystem::path lp = dir / (left_name + ".yaml"), rp = dir / (right_name + ".yaml");
  saveRosCameraInfo(lp, l);
  saveRosCameraInfo(rp, r);
  return {lp, rp};
}

StereoCalibration stereoFromRosCameraInfo(const RosCameraInfo& left, const RosCameraInfo& right,
                                          const std::string& left_subject,
                                          const std::string& right_subject,
                                          const Eigen::Matrix4d& table_to_left,
                                          const Eigen::Matrix4d& table_to_robot) {
  StereoCalibration c;
  c.left = cameraFromRosCameraInfo(left, left_subject);
  c.right = cameraFromRosCameraInfo(right, right_subject);
  if (c.left.image_size != c.right.image_size)
    fail(right_subject, "image_width",
         "image size " + std::to_string(right.image_width) + "x" +
             std::to_string(right.image_height) + " differs from the left camera's " +
             std::to_string(left.image_width) + "x" + std::to_string(left.image_height) + " (" +
             left_subject + ")");
  const Eigen::Matrix3d R1 = rotationOf(left, left_subject), R2 = rotationOf(right, right_subject);
  const Eigen::Matrix<double, 3, 4> P1 = projectionOf(left, left_subject);
  const Eigen::Matrix<double, 3, 4> P2 = projectionOf(right, right_subject);
  if (P1(0, 3) != 0.0 || P1(1, 3) != 0.0)
    fail(left_subject, "projection_matrix",
         "the left (first) camera of a stereo pair has no translation in its projection "
         "(found Tx = " +
             num(P1(0, 3)) + ", Ty = " + num(P1(1, 3)) + "); are left and right swapped?");
  if (!near(P1(0, 0), P2(0, 0), 1e-9) || !near(P1(1, 1), P2(1, 1), 1e-9))
    fail(right_subject, "projection_matrix",
         "focal length (" + num(P2(0, 0)) + ", " + num(P2(1, 1)) +
             ") differs from the left camera's rectified (" + num(P1(0, 0)) + ", " + num(P1(1, 1)) +
             "): not one rectified pair");
  const bool horizontal = P2(0, 3) != 0.0 && P2(1, 3) == 0.0;
  const bool vertical = P2(1, 3) != 0.0 && P2(0, 3) == 0.0;
  if (!horizontal && !vertical)
    fail(right_subject, "projection_matrix",
         P2(0, 3) == 0.0 ? "has no baseline (Tx = Ty = 0): not the second camera of a stereo pair"
                         : "has a baseline along both axes: not a rectified stereo pair");
  if (horizontal && !near(P1(1, 2), P2(1, 2), 1e-9))
    fail(right_subject, "projection_matrix",
         "principal row cy' = " + num(P2(1, 2)) + " differs from the left camera's " +
             num(P1(1, 2)) + ": rows of a rectified pair must line up");
  if (vertical && !near(P1(0, 2), P2(0, 2), 1e-9))
    fail(right_subject, "projection_matrix",
         "principal column cx' = " + num(P2(0, 2)) + " differs from the left camera's " +
             num(P1(0, 2)) + ": columns of a vertical rectified pair must line up");
  // The baseline in the projections is in metres (ROS's unit); the calibration's is mm.
  const Eigen::Vector3d t_rect =
      Eigen::Vector3d(P2(0, 3) / P2(0, 0), P2(1, 3) / P2(1, 1), 0.0) / kRosMetresPerMm;
  const double baseline_mm = t_rect.norm();
  if (baseline_mm < kRosMinBaselineMm || baseline_mm > kRosMaxBaselineMm)
    fail(right_subject, "projection_matrix",
         "baseline " + num(baseline_mm / 1000.0) +
             " m (Tx / fx'): camera_info gives it in metres, and a stereo camera over a table "
             "has one of " +
             num(kRosMinBaselineMm / 1000.0) + " to " + num(kRosMaxBaselineMm / 1000.0) +
             " m; a file with Tx in millimetres reads 1000 times too long");
  c.R = R2.transpose() * R1;
  c.T = R2.transpose() * t_rect;
  c.table_to_left = table_to_left;
  c.table_to_robot = table_to_robot;
  checkRigidTransform(table_to_left, left_subject, "table_to_left");
  checkRigidTransform(table_to_robot, left_subject, "table_to_robot");
  c.updateCameraPoses();
  c.check(left_subject);
  return c;
}

StereoCalibration loadRosCameraInfoPair(const std::filesystem::path& left,
                                        const std::filesystem::path& right,
                                        const Eigen::Matrix4d& table_to_left,
                                        const Eigen::Matrix4d& table_to_robot) {
  return stereoFromRosCameraInfo(loadRosCameraInfo(left), loadRosCameraInfo(right), left.string(),
                                 right.string(), table_to_left, table_to_robot);
}

namespace {

// 16 numbers row by row as a checked rigid transform under `key`.
Eigen::Matrix4d transformFromValues(const std::vector<double>& values, const std::string& subject,
                                    const std::string& key) {
  if (values.size() != 16)
    fail(subject, key,
         "a 4x4 transform needs 16 numbers (row by row), found " + std::to_string(values.size()));
  Eigen::Matrix4d T;
  for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = values[static_cast<std::size_t>(i)];
  checkRigidTransform(T, subject, key);
  return T;
}

}  // namespace

Eigen::Matrix4d loadRigidTransform(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  const std::string subject = path.string();
  checkNestingDepth(text, ErrorCode::InvalidCalibration, subject);
  Eigen::Matrix4d T;
  // OpenCV storage (a calibration file, or any file with a 4x4 matrix under a known key), or JSON
  // such as detect-stereo's and the exported targets' "table_to_robot": [[...], ...].
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{' && nlohmann::json::accept(text)) {
    // JSON (detect-stereo's output, exported targets): read here, as OpenCV's JSON reader refuses
    // the null and true values those files hold elsewhere.
    const nlohmann::json j = nlohmann::json::parse(text);
    std::string key;
    for (const char* k : {"table_to_robot", "transform"})
      if (j.contains(k) && !j[k].is_null()) {
        key = k;
        break;
      }
    if (key.empty())
      throw Error(ErrorCode::InvalidCalibration, subject,
                  "has no 'table_to_robot' or 'transform' matrix");
    const nlohmann::json& node = j[key];
    if (node.is_array()) {
      std::vector<double> values;
      for (const nlohmann::json& item : node) {
        if (item.is_array()) {
          if (item.size() != 4) fail(subject, key, "every row must have 4 numbers");
          for (const nlohmann::json& v : item) {
            if (!v.is_number()) fail(subject, key, "contains an entry that is not a number");
            values.push_back(v.get<double>());
          }
        } else if (item.is_number()) {
          values.push_back(item.get<double>());
        } else {
          fail(subject, key, "contains an entry that is not a number");
        }
      }
      return transformFromValues(values, subject, key);
    }
    // Otherwise (OpenCV's own JSON matrix, {"type_id": "opencv-matrix", ...}) OpenCV reads it.
  }
  const bool storage = text.rfind("%YAML", 0) == 0 ||
                       text.find("<opencv_storage>") != std::string::npos ||
                       text.find("!!opencv-matrix") != std::string::npos ||
                       (first != std::string::npos && text[first] == '{');
  if (storage) {
    checkIntegerRange(text, ErrorCode::InvalidCalibration, subject);
    cv::FileStorage fs;
    try {
      fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
    } catch (const cv::Exception& e) {
      throw Error(ErrorCode::InvalidCalibration, subject,
                  std::string("not a readable OpenCV storage or JSON file: ") + e.err);
    }
    if (!fs.isOpened())
      throw Error(ErrorCode::InvalidCalibration, subject,
                  "not a readable OpenCV storage or JSON file");
    cv::FileNode node;
    std::string key;
    for (const char* k : {"table_to_robot", "transform"}) {
      node = fs[k];
      if (node.empty() || node.isNone()) continue;
      key = k;
      break;
    }
    if (key.empty())
      throw Error(ErrorCode::InvalidCalibration, subject,
                  "has no 'table_to_robot' or 'transform' matrix");
    if (node.isSeq()) {
      // Four rows of four numbers, or 16 numbers row by row.
      std::vector<double> values;
      for (const cv::FileNode& item : node) {
        if (item.isSeq()) {
          if (item.size() != 4) fail(subject, key, "every row must have 4 numbers");
          for (const cv::FileNode& v : item) {
            if (!v.isReal() && !v.isInt())
              fail(subject, key, "contains an entry that is not a number");
            values.push_back(static_cast<double>(v));
          }
        } else if (item.isReal() || item.isInt()) {
          values.push_back(static_cast<double>(item));
        } else {
          fail(subject, key, "contains an entry that is not a number");
        }
      }
      return transformFromValues(values, subject, key);
    } else {
      cv::Mat m;
      try {
        node >> m;
      } catch (const cv::Exception&) {
        m.release();
      }
      if (m.rows != 4 || m.cols != 4 || m.channels() != 1)
        fail(subject, key, "must be a 4x4 matrix");
      m.convertTo(m, CV_64F);
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) T(r, c) = m.at<double>(r, c);
    }
    checkRigidTransform(T, subject, key);
    return T;
  }
  for (const char ch : text)
    if (ch == '\0' || (static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\r' &&
                        ch != '\t'))
      throw Error(ErrorCode::InvalidCalibration, subject,
                  "is not a text file (a 4x4 transform is read from OpenCV YAML, JSON or 16 "
                  "numbers in 4 rows)");
  std::vector<double> values;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (char& ch : line)
      if (ch == ',' || ch == ';' || ch == '[' || ch == ']' || ch == '\t' || ch == '\r') ch = ' ';
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      double v = 0.0;
      const char* b = w.data();
      const char* e = w.data() + w.size();
      if (b != e && *b == '+') ++b;
      const auto r = std::from_chars(b, e, v);
      if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
        throw Error(ErrorCode::InvalidCalibration, subject,
                    "line " + std::to_string(line_no) + ": '" + w + "' is not a finite number");
      values.push_back(v);
    }
  }
  if (values.size() != 16)
    throw Error(
        ErrorCode::InvalidCalibration, subject,
        "a 4x4 transform needs 16 numbers (row by row), found " + std::to_string(values.size()));
  for (int i = 0; i < 16; ++i) T(i / 4, i % 4) = values[static_cast<std::size_t>(i)];
  checkRigidTransform(T, subject, "transform");
  return T;
}

std::string rigidTransformText(const Eigen::Matrix4d& T) {
  std::string out = "# 4x4 rigid transform, row by row (rotation | translation in mm)\n";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      char buf[64];
      const auto res = std::to_chars(buf, buf + sizeof(buf), T(r, c));
      out.append(buf, res.ptr);
      out += c < 3 ? " " : "\n";
    }
  }
  return out;
}

}  // namespace fj::core
