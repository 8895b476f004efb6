#include "stereo/stereo_json.h"

#include <cmath>
#include <ctime>

#include "io/result_json.h"
#include "io/json_text.h"

namespace fj::core {
namespace {

using json = nlohmann::ordered_json;

// Rounds to a decimal unit (0.1, 0.01, ...) so that the shortest decimal form is printed.
double round_to(double v, double unit) {
  const double inv = std::round(1.0 / unit);
  return std::round(v * inv) / inv;
}
json vec(const Eigen::Vector2d& v, double unit = 0.01) {
  return json::array({round_to(v.x(), unit), round_to(v.y(), unit)});
}
json vec(const Eigen::Vector3d& v, double unit = 0.01) {
  return json::array({round_to(v.x(), unit), round_to(v.y(), unit), round_to(v.z(), unit)});
}
json matrix(const Eigen::Matrix4d& m) {
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) row.push_back(round_to(m(r, c), c < 3 ? 1e-6 : 1e-3));
    rows.push_back(row);
  }
  return rows;
}
Eigen::Vector3d direction(const Eigen::Matrix4d& T, const Eigen::Vector3d& d) {
  return T.topLeftCorner<3, 3>() * d;
}
std::string jointKindName(Finger f, JointKind k) {
  switch (k) {
    case JointKind::Tip:
      return "tip";
    case JointKind::Dip:
      return f == Finger::Thumb ? "cmc" : "dip";
    case JointKind::Pip:
      return f == Finger::Thumb ? "ip" : "pip";
    case JointKind::Mcp:
      return "mcp";
  }
  return "tip";
}
json handName(Handedness h) {
  return h == Handedness::Unknown ? json(nullptr) : json(std::string(toString(h)));
}

}  // namespace

std::string isoTimestamp(std::int64_t unix_ms) {
  const std::time_t secs = static_cast<std::time_t>(unix_ms / 1000);
  const int ms = static_cast<int>(unix_ms % 1000);
  std::tm tm{};
  gmtime_r(&secs, &tm);
  char buf[40];
  std::strftime(buf, sizeof(buf), "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof(out), "%s.%03dZ", buf, ms);
  return out;
}

json targetToJson(const ScanTarget& t, const Eigen::Matrix4d& table_to_robot,
                  const TargetOptions& options) {
  json j;
  j["name"] = t.name();
  j["finger"] = std::string(toString(t.finger));
  j["joint"] = jointKindName(t.finger, t.kind);
  j["usable"] = t.usable;
  j["joint_table_mm"] = vec(t.joint_table_mm);
  j["contact_table_mm"] = vec(t.contact_table_mm);
  j["joint_robot_mm"] = vec(transformPoint(table_to_robot, t.joint_table_mm));
  j["contact_robot_mm"] = vec(transformPoint(table_to_robot, t.contact_table_mm));
  j["direction_table"] = vec(t.direction_table, 1e-5);
  j["axis_table"] = vec(t.axis_table, 1e-5);
  j["normal_table"] = vec(t.normal_table, 1e-5);
  j["direction_robot"] = vec(direction(table_to_robot, t.direction_table), 1e-5);
  j["axis_robot"] = vec(direction(table_to_robot, t.axis_table), 1e-5);
  j["normal_robot"] = vec(direction(table_to_robot, t.normal_table), 1e-5);
  j["finger_radius_mm"] = round_to(t.finger_radius_mm, 0.01);
  j["footprint_mm"] = json::array({options.probe_length_mm, options.probe_width_mm});
  json corners = json::array();
  for (const Eigen::Vector3d& c : probeFootprint(t, options)) corners.push_back(vec(c));
  j["footprint_table_mm"] = corners;
  j["probe_to_table"] = matrix(t.probe_to_table);
  j["probe_to_robot"] = matrix(t.probe_to_robot);
  return j;
}

json stereoResultToJson(const StereoResult& r, const std::string& left_file,
                        const std::string& right_file, const Eigen::Matrix4d& table_to_robot,
                        const TargetOptions& options) {
  json j;
  j["left"] = left_file;
  j["right"] = right_file;
  j["status"] = std::string(toString(r.status));
  j["hand"] = handName(r.hand);
  j["rectified"] = r.rectified;
  j["timing_ms"] = round_to(r.total_ms, 0.1);
  j["usable_joints"] = r.usableJointCount();
  j["usable_targets"] = r.usableTargetCount();
  json joints = json::array();
  for (const StereoJoint& s : r.joints) {
    json e;
    e["name"] = s.name();
    e["finger"] = std::string(toString(s.finger));
    e["joint"] = jointKindName(s.finger, s.kind);
    e["valid_left"] = s.valid_left;
    e["valid_right"] = s.valid_right;
    e["left_px"] = s.valid_left ? vec(s.left_raw_px) : json(nullptr);
    e["right_px"] = s.valid_right ? vec(s.right_raw_px) : json(nullptr);
    e["left_rectified_px"] = s.valid_left && r.rectified ? vec(s.left_px) : json(nullptr);
    e["right_rectified_px"] = s.valid_right && r.rectified ? vec(s.right_px) : json(nullptr);
    e["refined"] = s.refined;
    e["triangulated"] = s.triangulated;
    e["usable"] = s.usable;
    json issues = json::array();
    for (JointIssue i : s.issues) issues.push_back(std::string(toString(i)));
    e["issues"] = issues;
    if (s.triangulated) {
      e["table_mm"] = vec(s.table_mm);
      e["camera_mm"] = vec(s.camera_mm);
      e["robot_mm"] = vec(s.robot_mm);
      e["reprojection_error_px"] = {{"left", round_to(s.reprojection_left_px, 0.001)},
                                    {"right", round_to(s.reprojection_right_px, 0.001)}};
      e["epipolar_error_px"] = round_to(s.epipolar_px, 0.001);
      e["parallax_deg"] = round_to(s.parallax_deg, 0.001);
    } else {
      e["table_mm"] = nullptr;
      e["camera_mm"] = nullptr;
      e["robot_mm"] = nullptr;
      e["reprojection_error_px"] = nullptr;
      e["epipolar_error_px"] =
          s.valid_left && s.valid_right && r.status == StereoStatus::Triangulated
              ? json(round_to(s.epipolar_px, 0.001))
              : json(nullptr);
      e["parallax_deg"] = nullptr;
    }
    joints.push_back(e);
  }
  j["joints"] = joints;
  json targets = json::array();
  if (r.status == StereoStatus::Triangulated)
    for (const ScanTarget& t : r.targets)
      targets.push_back(targetToJson(t, table_to_robot, options));
  j["targets"] = targets;
  j["left_detection"] = resultToJson(r.left, left_file);
  j["right_detection"] = resultToJson(r.right, right_file);
  return j;
}

json stereoDocument(const json& pairs, const std::string& calibration_file,
                    const StereoCalibration& calibration) {
  json doc;
  doc["format"] = "fingerjoint_stereo_detections";
  doc["version"] = kStereoJsonVersion;
  doc["calibration"] = calibration_file;
  doc["baseline_mm"] = round_to(calibration.baselineMm(), 0.001);
  doc["units"] = {{"position", "mm"}, {"image", "px, origin at the centre of the top-left pixel"}};
  doc["frames"] = {{"table", "z up, table plane z = 0 (defined by the calibration's table board)"},
                   {"camera", "left camera, OpenCV convention: x right, y down, z forwards"},
                   {"robot", "robot base frame (table_to_robot of the calibration)"}};
  doc["table_to_robot"] = matrix(calibration.table_to_robot);
  doc["pairs"] = pairs;
  return doc;
}

std::string robotHelloMessage() {
  json j;
  j["type"] = "hello";
  j["protocol"] = "fingerjoint-targets";
  j["version"] = kRobotProtocolVersion;
  j["frame_id"] = "robot_base";
  j["units"] = "mm";
  return jsonText(j);
}

std::string robotTargetsMessage(const StereoResult& r, const Eigen::Matrix4d& table_to_robot,
                                std::uint64_t sequence, std::int64_t unix_ms,
                                std::int64_t source_frame, const TargetOptions& options) {
  json j;
  j["type"] = "targets";
  j["version"] = kRobotProtocolVersion;
  j["sequence"] = sequence;
  j["timestamp"] = isoTimestamp(unix_ms);
  j["timestamp_ms"] = unix_ms;
  j["source_frame"] = source_frame;
  j["frame_id"] = "robot_base";
  j["probe_frame_id"] = "probe";
  j["units"] = "mm";
  j["hand"] = handName(r.hand);
  j["probe"] = {{"length_mm", options.probe_length_mm}, {"width_mm", options.probe_width_mm}};
  j["usable_count"] = r.usableTargetCount();
  json targets = json::array();
  for (const ScanTarget& t : r.targets) {
    json e;
    e["name"] = t.name();
    e["finger"] = std::string(toString(t.finger));
    e["joint"] = jointKindName(t.finger, t.kind);
    e["usable"] = t.usable;
    e["position"] = vec(transformPoint(table_to_robot, t.contact_table_mm));
    e["joint_position"] = vec(transformPoint(table_to_robot, t.joint_table_mm));
    e["direction"] = vec(direction(table_to_robot, t.direction_table), 1e-5);
    e["axis"] = vec(direction(table_to_robot, t.axis_table), 1e-5);
    e["normal"] = vec(direction(table_to_robot, t.normal_table), 1e-5);
    e["probe_pose"] = matrix(table_to_robot * t.probe_to_table);
    targets.push_back(e);
  }
  j["targets"] = targets;
  return jsonText(j);
}

json targetsDocument(const StereoResult& r, const Eigen::Matrix4d& table_to_robot,
                     std::int64_t unix_ms, const TargetOptions& options) {
  json doc;
  doc["format"] = "fingerjoint_scan_targets";
  doc["version"] = kStereoJsonVersion;
  doc["created"] = isoTimestamp(unix_ms);
  doc["hand"] = handName(r.hand);
  doc["frame"] = "robot_base";
  doc["units"] = "mm";
  doc["table_to_robot"] = matrix(table_to_robot);
  doc["probe"] = {{"length_mm", options.probe_length_mm}, {"width_mm", options.probe_width_mm}};
  json targets = json::array();
  for (const ScanTarget& t : r.targets) targets.push_back(targetToJson(t, table_to_robot, options));
  doc["targets"] = targets;
  return doc;
}

}  // namespace fj::core
