// Intrinsic and stereo calibration of the camera pair from image pairs of a calibration board
// (OpenCV calib3d), with a report of every pair: used, or rejected and why.
//
// Steps: detect the board in both images of every pair; calibrate each camera from all its views
// that show the board (plumb_bob); drop views whose reprojection RMS is an outlier and calibrate
// again; calibrate the pair (cv::stereoCalibrate, refining the intrinsics together with R and T)
// from the pairs that show the board in both images; define the table frame from the pair whose
// board lies flat on the table (origin at its first inner corner, x along its first row, z up
// towards the cameras). Units: mm (from the board's square size) and px.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "geometry/stereo_calibration.h"
#include "stereo/board.h"

namespace fj::core {

struct CalibrationPair {
  std::string name;  // e.g. "01" for left_01.png + right_01.png
  std::filesystem::path left, right;
};

// The board pairs of a folder, sorted by name: DIR/left/NAME with DIR/right/NAME, or files in DIR
// whose names contain "left" with the same name with "right" in its place (left_01.png +
// right_01.png, charuco_left_01.png + charuco_right_01.png). Image files only (png, jpg, jpeg,
// bmp, tif, tiff). A left image without a right one is reported as a pair with an empty `right`.
// Throws Error(FileNotFound) when the folder does not exist or holds no left images.
std::vector<CalibrationPair> findCalibrationPairs(const std::filesystem::path& dir);

struct CalibrationOptions {
  BoardSpec board;
  // The pair whose board lies flat on the table and so defines the table frame (by name). Unset:
  // a pair whose name contains "table", else the first used pair (with a warning: that board is
  // probably not lying on the table).
  std::optional<std::string> table_pair;
  Eigen::Matrix4d table_to_robot = Eigen::Matrix4d::Identity();
  int min_pairs = 4;             // stereo pairs needed
  double max_view_rms_px = 1.0;  // views above max(this, 3 x the median RMS) are dropped
  int min_charuco_corners = 8;   // per view, and common to both views of a pair
  bool fix_k3 = false;           // fix the 6th-order radial term at 0 (few or central views)
  // Throws Error(InvalidOptions, "<field>", why).
  void check() const;
};

struct PairReport {
  std::string name;
  std::filesystem::path left, right;
  // Why the pair is not used for the stereo calibration, a code the UI translates (empty when
  // used): left_unreadable, right_unreadable, right_missing, size_mismatch, board_not_found_left,
  // board_not_found_right, board_not_found_both, too_few_common_corners, reprojection_outlier,
  // charuco_unsupported. `detail` is the English explanation for logs and the CLI.
  std::string failure;
  std::string detail;
  bool board_left = false, board_right = false;  // found in each image
  int corners_left = 0, corners_right = 0, common_corners = 0;
  bool used_left = false, used_right = false;    // in each camera's intrinsic calibration
  bool used_stereo = false;                      // in the stereo calibration
  double rms_left_px = 0.0, rms_right_px = 0.0;  // this view's reprojection RMS (when used)
  bool defines_table = false;
};

struct CalibrationReport {
  StereoCalibration calibration;
  std::vector<PairReport> pairs;
  int used_pairs = 0;
  double rms_left_px = 0.0, rms_right_px = 0.0, rms_stereo_px = 0.0;
  std::string table_pair;              // the pair that defined the table frame
  bool table_from_flat_board = false;  // false: a stand-in (no pair was named or called "table")
  std::vector<std::string> warnings;   // English, for logs and the CLI
};

// (done, total, what): return false to cancel (calibrateStereo then throws CalibrationCancelled).
using CalibrationProgress = std::function<bool(int done, int total, const std::string& what)>;

class CalibrationCancelled : public std::runtime_error {
 public:
  CalibrationCancelled() : std::runtime_error("calibration cancelled") {}
};

// Runs the whole calibration. Throws Error(InvalidOptions) for bad options,
// Error(InvalidCalibration,
// "<first pair's folder>", why) when fewer than min_pairs pairs show the board in both images or
// the optimisation fails, CalibrationCancelled.
CalibrationReport calibrateStereo(const std::vector<CalibrationPair>& pairs,
                                  const CalibrationOptions& options,
                                  const CalibrationProgress& progress = {});

// The same on images in memory (any format toBgr8 accepts), e.g. rendered in tests.
struct CalibrationImages {
  std::string name;
  cv::Mat left, right;
};
CalibrationReport calibrateStereoImages(const std::vector<CalibrationImages>& pairs,
                                        const CalibrationOptions& options,
                                        const CalibrationProgress& progress = {});

// The report as JSON text (for `calibrate --report` and the wizard's "save report").
std::string calibrationReportJson(const CalibrationReport& report);

}  // namespace fj::core
