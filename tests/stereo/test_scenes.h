// Scenes built in code for the stereo tests: a small calibrated rig, calibration boards rendered
// through its cameras (exact ray casting with the cameras' distortion, supersampled), hands given
// as 3D joints and turned into the detections each camera would report.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <random>
#include <string>
#include <vector>

#include "detector/detection_result.h"
#include "geometry/stereo_calibration.h"
#include "stereo/board.h"
#include "stereo/stereo_result.h"

namespace fj::test {

// A Bumblebee2-like rig at `size` (focal length 1.5 x the width): 120 mm baseline along table x,
// 600 mm above the table, converging by 3 degrees, plumb_bob distortion, a rotated robot frame.
core::StereoCalibration testRig(cv::Size size = {640, 480});

// Renders a board (board frame as in stereo/board.h, z = 0 the printed face) through a camera.
// Board squares: the corner square beyond inner corner 0 is black; a white margin of one square;
// the table around it at grey level 70. `noise` grey levels of Gaussian noise.
class BoardRenderer {
 public:
  explicit BoardRenderer(const core::PinholeCamera& camera, int supersampling = 2);
  cv::Mat render(const Eigen::Matrix4d& board_to_table, const core::BoardSpec& spec,
                 double noise = 1.0, unsigned seed = 1) const;

 private:
  core::PinholeCamera camera_;
  int ss_;
  cv::Mat rays_;  // CV_32FC3 table-frame ray directions per sub-pixel
};

// Random board poses in front of both cameras (tilted up to 35 degrees, 40..200 mm above the
// table), every corner of the printed area inside both images with a margin.
std::vector<Eigen::Matrix4d> boardPoses(const core::StereoCalibration& rig,
                                        const core::BoardSpec& spec, int count, unsigned seed);
// A board lying flat on the table, its first inner corner at (x, y), rows along angle `yaw`
// (radians from table x), oriented so that its rows and columns appear clockwise from above.
Eigen::Matrix4d flatBoardPose(double x, double y, double yaw);

// A hand as the 19 joints of stereo_result.h's order, table mm: five straight fingers fanned
// out from a palm at (x, y) towards `yaw`, joints at heights of 6..12 mm.
std::array<Eigen::Vector3d, core::kStereoJointCount> handJoints(double x, double y, double yaw);

// What a perfect detector in `camera` would report for those joints: status Detected, the joints'
// projections, finger directions and widths (16 mm fingers).
core::DetectionResult detectionOf(
    const std::array<Eigen::Vector3d, core::kStereoJointCount>& joints,
    const core::PinholeCamera& camera, core::Handedness hand = core::Handedness::Right);

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

}  // namespace fj::test
