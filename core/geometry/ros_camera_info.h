// ROS camera_info YAML (the format of camera_calibration_parsers / camera_info_manager): one file
// per camera.
//
//   image_width: 1024
//   image_height: 768
//   camera_name: left
//   camera_matrix:            {rows: 3, cols: 3, data: [fx, 0, cx, 0, fy, cy, 0, 0, 1]}  (px)
//   distortion_model: plumb_bob
//   distortion_coefficients:  {rows: 1, cols: 5, data: [k1, k2, p1, p2, k3]}
//   rectification_matrix:     {rows: 3, cols: 3, data: [...]}  rotation into the rectified frame
//   projection_matrix:        {rows: 3, cols: 4, data: [...]}  px, rectified camera; for the right
//                                                   camera of a stereo pair P(0,3) = -fx' *
//                                                   baseline, the baseline in metres (ROS
//                                                   measures lengths in metres, REP 103)
// (the matrices are written as block mappings with `rows:`, `cols:` and a `data:` flow sequence.)
//
// Why a reader of our own: cv::FileStorage needs the "%YAML:1.0" header ROS files lack and does not
// read every flow-sequence layout ROS tools write, so it fails or silently returns empty nodes on
// plain ROS files. This is a small, strict reader for exactly the layout above: an optional
// "%YAML 1.x" / "---" header, `#` comments, the eight keys once each (any order, nothing else),
// matrices as block mappings of rows/cols/data with `data` as a flow sequence (which may run over
// several lines) or a block sequence of `- value` lines, scalars plain or quoted. Tabs, flow
// mappings, anchors and unknown or duplicate keys are refused with an error naming the file, the
// line and the key.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/pinhole_camera.h"

namespace fj::core {

struct RosCameraInfo {
  int image_width = 0, image_height = 0;  // px
  std::string camera_name;
  std::array<double, 9> camera_matrix{};  // row-major K, px
  std::string distortion_model = "plumb_bob";
  std::vector<double> distortion_coefficients;   // k1 k2 p1 p2 k3
  std::array<double, 9> rectification_matrix{};  // row-major
  std::array<double, 12> projection_matrix{};    // row-major 3x4, px
};

// The YAML text, in the layout camera_calibration_parsers writes. Numbers are written in their
// shortest exact form, so reading gives back the same doubles.
std::string toRosYaml(const RosCameraInfo& info);

// Parses the layout described above. Throws Error(InvalidCalibration, subject, "line N: key
// '<key>': why") for anything else, and for inconsistent contents: rows * cols != data size, wrong
// matrix shapes, a distortion model other than plumb_bob with 5 coefficients, non-positive image
// size or focal length, non-finite numbers.
RosCameraInfo parseRosCameraInfo(std::string_view text, const std::string& subject);

// File forms (atomic write). load throws Error(FileNotFound / FileUnreadable / InvalidCalibration).
void saveRosCameraInfo(const std::filesystem::path& path, const RosCameraInfo& info);
RosCameraInfo loadRosCameraInfo(const std::filesystem::path& path);

// A single camera: rectification = identity, projection = [K | 0].
RosCameraInfo toRosCameraInfo(const PinholeCamera& camera, const std::string& name);
// The intrinsics of a camera_info (its pose is left at identity: camera_info has none). Validates
// as PinholeCamera::check does; throws Error(InvalidCalibration, subject, ...).
PinholeCamera cameraFromRosCameraInfo(const RosCameraInfo& info, const std::string& subject);

// ROS camera_info measures the baseline in its projection matrices in metres (P(0,3) = -fx' * B
// with B in m, as ROS's camera_calibration and stereo_image_proc have it); this project's
// calibration is in mm.
inline constexpr double kRosMetresPerMm = 1e-3;

}  // namespace fj::core
