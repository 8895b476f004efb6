// Accuracy of the stereo pipeline against the exact truth of synthetic stereo pairs
// (`fingerjoint-cli synth --stereo` writes DIR/truth.json: per pair every keypoint's table-frame
// position in mm and its px and visibility in both raw images).
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "stereo/stereo_result.h"

namespace fj::core {

struct TruthKeypoint {
  Eigen::Vector3d table_mm = Eigen::Vector3d::Zero();
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero(), right_px = Eigen::Vector2d::Zero();
  int left_visibility = 0, right_visibility = 0;  // 2 visible, 1 covered, 0 outside the image
};

struct StereoTruthPair {
  int id = 0;
  std::filesystem::path left, right;  // resolved against the truth file's folder
  std::string table;                  // "dark" or "light"
  std::string hand;                   // "left" or "right"
  double finger_width_left_px = 0.0, finger_width_right_px = 0.0;
  std::map<std::string, TruthKeypoint> keypoints;  // by name (thumb_ip, index_pip, ...)
};

struct StereoTruth {
  std::filesystem::path calibration;                        // resolved, may be empty
  std::filesystem::path background_left, background_right;  // resolved, may be empty
  std::vector<StereoTruthPair> pairs;
};

// Reads DIR/truth.json. Throws Error(FileNotFound / FileUnreadable) and Error(InvalidLabels,
// path, "pairs[i].<field>: why") for a malformed document.
StereoTruth loadStereoTruth(const std::filesystem::path& path);

// One triangulated joint compared with the truth.
struct JointAccuracy {
  int pair_id = 0;
  std::string name;
  std::string table;
  bool usable = false;
  double error_mm = 0.0;                                // |table_mm - truth|
  Eigen::Vector3d error_vec = Eigen::Vector3d::Zero();  // table_mm - truth, mm
  double left_2d_px = 0.0, right_2d_px = 0.0;           // raw-image detection error per image, px
  bool within_half_width = false;  // both 2D errors below half the pair's finger width
};

// The triangulated joints of `result` (detections of `pair`) against its truth.
std::vector<JointAccuracy> compareWithTruth(const StereoResult& result,
                                            const StereoTruthPair& pair);

struct AccuracySummary {
  int pairs = 0;               // pairs evaluated
  int triangulated_pairs = 0;  // with status Triangulated
  int joints = 0;              // joints counted (usable and within half a finger width)
  int excluded_2d = 0;         // usable joints left out: a 2D detection beyond half a width
  double median_mm = 0.0, p90_mm = 0.0, p99_mm = 0.0, max_mm = 0.0;
  double within_1mm = 0.0, within_3mm = 0.0;  // fractions of `joints`
  double median_2d_px = 0.0;                  // median 2D detection error of those joints
};

// Statistics over the usable joints whose 2D detections are within half a finger width in both
// images (the accuracy criterion of the stereo issue). `pairs` and `triangulated` are counted by
// the caller.
AccuracySummary summarise(const std::vector<JointAccuracy>& joints, int pairs,
                          int triangulated_pairs);

}  // namespace fj::core
