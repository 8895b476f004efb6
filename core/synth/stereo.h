// Stereo synthetic data: the same 3D hand rendered by two calibrated cameras over one table, and
// calibration-board views for calibration tests.
//
// The default rig resembles a Point Grey Bumblebee2 over the table: 120 mm baseline along table x,
// both cameras 600 mm above the table, converging by 3 deg each towards the working-area centre,
// slightly different intrinsics and plumb_bob distortion per camera.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/stereo_calibration.h"
#include "synth/generator.h"

namespace fj::core {

// The default rig for images of `size` (the focal length scales with the width: 1536 px at 1024).
StereoCalibration defaultStereoCalibration(cv::Size size = {1024, 768});

struct StereoFrame {
  cv::Mat left, right;            // CV_8UC3
  cv::Mat left_part, right_part;  // CV_8U part ids of the renders
  SynthTruth truth;               // hand, pose, table; truth.view is the left camera's view
  SynthView left_view, right_view;
};

enum class BoardKind { Chessboard, Charuco };

// A calibration board posed in front of both cameras (raised and tilted over the table).
struct BoardView {
  BoardKind kind = BoardKind::Chessboard;
  cv::Mat left, right;             // CV_8UC3
  Eigen::Matrix4d board_to_table;  // board frame (mm; inner corner (0, 0) at the origin, x along
                                   // the 9 corners, y along the 6, z out of the printed face)
  cv::Size inner_corners{9, 6};
  double square_mm = 25.0;
  // Inner corners (chessboard) or ChArUco corners, row by row: table mm and image px per camera.
  std::vector<Eigen::Vector3d> corners_table;
  std::vector<Eigen::Vector2d> corners_left, corners_right;
};

// True when this build can draw ChArUco boards (OpenCV's aruco module was found).
bool charucoAvailable();

class StereoGenerator {
 public:
  // One table and light for the whole run (chosen from options.table with the run's seed); each
  // pair has its own hand. options.image_size must equal the calibration's; options.camera is
  // ignored. Throws Error(InvalidOptions / InvalidCalibration).
  explicit StereoGenerator(const SynthOptions& options,
                           const std::optional<StereoCalibration>& calibration = std::nullopt);

  StereoFrame pair(int index) const;
  // With `still`, every pair shows the hand of pair 0 with only tremor and sensor noise (a still
  // sequence seen by both cameras).
  StereoFrame stillPair(int index, double fps = 15.0) const;
  // A 9x6 chessboard with 25 mm squares (or a ChArUco board of 10x7 squares, 25 mm, markers
  // 18 mm, DICT_4X4_50; throws Error(InvalidOptions) when !charucoAvailable()) at a random pose
  // fully visible in both images.
  BoardView board(int index, BoardKind kind = BoardKind::Chessboard) const;

  const StereoCalibration& calibration() const { return calibration_; }
  const cv::Mat& backgroundLeft() const { return background_left_; }
  const cv::Mat& backgroundRight() const { return background_right_; }
  TableKind table() const;

 private:
  struct Scene;
  StereoFrame render(const HandModel& hand, const HandPose& pose, std::int64_t noise_index) const;
  SynthOptions options_;
  StereoCalibration calibration_;
  std::shared_ptr<const Scene> scene_;
  cv::Mat background_left_, background_right_;
};

}  // namespace fj::core
