// JSON forms of the stereo results: the document `fingerjoint-cli detect-stereo` writes (schema in
// the README) and the messages published to the robot controller (JSON lines).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/stereo_calibration.h"
#include "stereo/scan_target.h"
#include "stereo/stereo_result.h"

namespace fj::core {

inline constexpr int kStereoJsonVersion = 1;
inline constexpr int kRobotProtocolVersion = 1;

// One entry of the "pairs" array: left, right (file names as given), status, hand, timing_ms,
// left_detection / right_detection (the detect JSON entries, io/result_json.h, in px of the
// images they ran on), joints (19: name, finger, joint, valid_left, valid_right, left_px,
// right_px (raw image px), left_rectified_px, right_rectified_px, triangulated, usable, issues,
// table_mm, camera_mm, robot_mm, reprojection_error_px {left, right}, epipolar_error_px,
// parallax_deg) and targets (14). mm rounded to 0.01, px to 0.01, unit vectors to 1e-5.
nlohmann::ordered_json stereoResultToJson(const StereoResult& result, const std::string& left_file,
                                          const std::string& right_file,
                                          const Eigen::Matrix4d& table_to_robot,
                                          const TargetOptions& options = {});

// A scan target: name, finger, joint, usable, joint_table_mm, contact_table_mm, joint_robot_mm,
// contact_robot_mm, direction_table, axis_table, normal_table, direction_robot, axis_robot,
// normal_robot, finger_radius_mm, footprint_mm [length, width], footprint_table_mm (4 corners),
// probe_to_table and probe_to_robot (4x4, row-major nested arrays).
nlohmann::ordered_json targetToJson(const ScanTarget& target, const Eigen::Matrix4d& table_to_robot,
                                    const TargetOptions& options = {});

// {"format": "fingerjoint_stereo_detections", "version": 1, "calibration": ..., "units": ...,
//  "frames": ..., "pairs": [...]}
nlohmann::ordered_json stereoDocument(const nlohmann::ordered_json& pairs,
                                      const std::string& calibration_file,
                                      const StereoCalibration& calibration);

// The robot protocol (README, "Stereo and the robot interface"): one JSON object per line, UTF-8,
// '\n'-terminated. The greeting sent on connection:
//   {"type":"hello","protocol":"fingerjoint-targets","version":1,"frame_id":"robot_base",
//    "units":"mm"}
std::string robotHelloMessage();
// One message per stable joint set: {"type":"targets","version":1,"sequence":N,
// "timestamp":"<ISO 8601 UTC, ms>","timestamp_ms":<Unix ms>,"source_frame":<index of the frame
// pair, -1 when unknown>,"frame_id":"robot_base","probe_frame_id":"probe","units":"mm",
// "hand":"left|right|null","probe":{"length_mm","width_mm"},"usable_count":n,"targets":[all 14
// targets: name, finger, joint, usable, position (contact point, robot mm), joint_position,
// direction, axis, normal (unit, robot frame), probe_pose (probe to robot_base, 4x4 row-major,
// mm)]}. The robot must skip targets whose "usable" is false. Without the trailing newline.
std::string robotTargetsMessage(const StereoResult& result, const Eigen::Matrix4d& table_to_robot,
                                std::uint64_t sequence, std::int64_t unix_ms,
                                std::int64_t source_frame = -1, const TargetOptions& options = {});

// The targets export file: {"format": "fingerjoint_scan_targets", "version": 1, "created": ISO
// time, "hand", "frame": "robot_base", "table_to_robot", "probe", "targets": [targetToJson...]}.
nlohmann::ordered_json targetsDocument(const StereoResult& result,
                                       const Eigen::Matrix4d& table_to_robot, std::int64_t unix_ms,
                                       const TargetOptions& options = {});

// ISO 8601 UTC with milliseconds ("2026-12-14T21:30:00.123Z").
std::string isoTimestamp(std::int64_t unix_ms);

}  // namespace fj::core
