// Stereo rectification of a calibrated pair: both images re-projected onto a common plane so that
// epipolar lines are image rows (horizontal rig) and the same table point has the same row in
// both images. Rotations from cv::stereoRectify; focal length and principal points chosen to keep
// the images' content where it was (see compute()). The ROS camera_info export of this project
// (stereo/calibration_io.h) writes exactly these matrices.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "geometry/pinhole_camera.h"
#include "geometry/stereo_calibration.h"

namespace fj::core {

struct StereoRectification {
  cv::Size image_size;  // px, the same for the raw and the rectified images
  // Rotations camera -> rectified camera (R1 for the left camera, R2 for the right).
  Eigen::Matrix3d R1 = Eigen::Matrix3d::Identity(), R2 = Eigen::Matrix3d::Identity();
  // Rectified projection matrices (px): P1 = [f 0 cx1 0; 0 f cy 0; 0 0 1 0],
  // P2 = [f 0 cx2 Tx*f; 0 f cy 0; 0 0 1 0] acting on rectified-left-camera coordinates (mm), with
  // (Tx, 0, 0) = R2 T the right camera's position in them (Tx < 0 for a right camera on the right).
  // A vertical rig has (0, Ty, 0) instead, a common cx and a cy per camera. f is the mean of the
  // raw focal lengths; cx1 and cx2 put each raw optical axis at the image centre (cy: their mean).
  Eigen::Matrix<double, 3, 4> P1 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix<double, 3, 4> P2 = Eigen::Matrix<double, 3, 4>::Zero();
  Eigen::Matrix4d Q = Eigen::Matrix4d::Identity();  // disparity-to-depth (cv::reprojectImageTo3D)
  bool vertical = false;  // the rig is vertical: epipolar lines are columns instead of rows
  // The rectified cameras as ideal pinhole cameras (no distortion) posed in the table frame.
  PinholeCamera left, right;
  // cv::remap maps (CV_16SC2 + CV_16UC1 fixed point) from rectified to raw images.
  cv::Mat left_map1, left_map2, right_map1, right_map2;

  // Throws Error(InvalidCalibration) when the calibration fails check() (subject "calibration").
  static StereoRectification compute(const StereoCalibration& calibration);

  cv::Mat rectifyLeft(const cv::Mat& raw) const;  // bilinear; same size and type
  cv::Mat rectifyRight(const cv::Mat& raw) const;

  // Point maps between raw (distorted) image px and rectified image px.
  Eigen::Vector2d leftToRectified(const Eigen::Vector2d& raw_px) const;
  Eigen::Vector2d rightToRectified(const Eigen::Vector2d& raw_px) const;
  Eigen::Vector2d leftFromRectified(const Eigen::Vector2d& rect_px) const;
  Eigen::Vector2d rightFromRectified(const Eigen::Vector2d& rect_px) const;

  // The rectified focal length (px) and baseline (mm, > 0).
  double focalPx() const { return P1(0, 0); }
  double baselineMm() const;

 private:
  PinholeCamera raw_left_, raw_right_;  // the calibration's cameras (with distortion)
};

}  // namespace fj::core
