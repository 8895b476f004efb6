// The stereo pipeline entry point: one call per frame pair.
//
//   StereoDetector stereo(StereoCalibration::load("calib.yaml"));
//   stereo.setBackgrounds(bg_left, bg_right);                // optional, raw images
//   StereoResult r = stereo.detect(left, right);             // raw camera images
//   StabilityUpdate u = monitor.update(r.guidanceResult(), t, &joints = r.jointSet());
//
// Stages: rectify both images (optional, default on), detect the hand in each (two Detector
// instances, on two threads), match joints by identity (finger and joint kind), triangulate each
// joint seen in both images (linear triangulation, Gauss-Newton refinement of the reprojection
// error), check it (reprojection error per image, epipolar disagreement, parallax, height above
// the table), convert it to the camera, table and robot frames and compute the scan targets.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "detector/detector.h"
#include "detector/detector_options.h"
#include "geometry/stereo_calibration.h"
#include "stereo/rectification.h"
#include "stereo/scan_target.h"
#include "stereo/stereo_result.h"
#include "stereo/triangulation.h"

namespace fj::core {

struct StereoOptions {
  DetectorOptions detector;  // the same for both images
  bool rectify = true;       // detect in rectified images (else in the raw ones)
  bool parallel = true;      // run the two detections on two threads
  // Refine the correspondence of each joint seen in both (rectified) images before triangulating
  // it: move both detections onto the finger's centre line measured in each image to sub-pixel
  // (centre_line.h), then onto a common epipolar line, sharing the correction between the
  // along-finger direction (where the detector's position is uncertain by `along_sigma_px`) and
  // the across direction (uncertain by the centre line's CentreLine::sigma_px). When off, the
  // detections are triangulated as they are.
  bool refine = true;
  // How much the detector's position along the finger may differ between the two images, px of
  // 1024 px wide images (scaled linearly with the width), per joint kind (tip, DIP, PIP, MCP).
  // Measured on synthetic pairs: the tip is a silhouette feature seen alike by both cameras, the
  // joints are placed by finger-width ratios and differ more (the thumb's IP counts as a PIP).
  std::array<double, 4> along_sigma_px = {0.6, 1.5, 1.8, 2.7};
  double edge_sigma_px = 0.25;  // one cross-section's midpoint between the finger's edges
  // Thresholds that make a triangulated joint unusable. Reprojection and epipolar errors in image
  // px (of 1024 px wide images; scaled linearly with the image width).
  double max_reprojection_px = 4.0;
  double max_epipolar_px = 8.0;
  double min_parallax_deg = 2.0;
  double min_height_mm = -5.0;  // height of a joint (the centre of the finger) above the table
  double max_height_mm = 50.0;  // plane, mm: a hand lying on the table
  // ... and from the median height of the other usable joints of its finger, mm.
  double max_finger_height_spread_mm = 10.0;
  TargetOptions targets;

  // Throws Error(InvalidOptions, "<field>", why) (the detector's own check included).
  void check() const;
};

class StereoDetector {
 public:
  // Throws Error(InvalidCalibration) for a calibration failing check() and Error(InvalidOptions).
  explicit StereoDetector(const StereoCalibration& calibration, const StereoOptions& options = {});
  ~StereoDetector();
  StereoDetector(StereoDetector&&) noexcept;
  StereoDetector& operator=(StereoDetector&&) noexcept;

  void setOptions(const StereoOptions& options);  // validates; throws Error(InvalidOptions)
  const StereoOptions& options() const { return options_; }
  const StereoCalibration& calibration() const { return calibration_; }
  const StereoRectification& rectification() const { return rectification_; }

  // Empty-table frames of both raw cameras (rectified here when options().rectify). Empty Mats
  // clear them. Throws Error as Detector::setBackground does.
  void setBackgrounds(const cv::Mat& left, const cv::Mat& right, double noise_sigma = 0.0);

  // One frame pair of raw camera images (any format the detector accepts). Never throws for bad
  // frames: they give StereoStatus::Error with the detection's message.
  StereoResult detect(const cv::Mat& left, const cv::Mat& right);

  // The 3D stages alone, on detections made in the images described by `rectified`
  // (rectified px when true, raw px when false). `left_image`/`right_image` (the images the
  // detections ran on, BGR8) are used by the refinement; pass empty Mats to skip it.
  StereoResult triangulateDetections(DetectionResult left, DetectionResult right, bool rectified,
                                     const cv::Mat& left_image = {},
                                     const cv::Mat& right_image = {}) const;

  // Replaces the usable joints' table positions by `stable` (a JointSet as jointSet() gives, e.g.
  // StabilityUpdate::stable_joints averaged over the hold; NaN slots keep the frame's position)
  // and recomputes the camera and robot positions and the targets. Does nothing when the sizes
  // differ.
  void applyStableJoints(StereoResult& result, const JointSet& stable) const;

  // The cameras the detections are made in (rectified or raw).
  const PinholeCamera& leftCamera(bool rectified) const;
  const PinholeCamera& rightCamera(bool rectified) const;

 private:
  void finishJoint(StereoJoint& j, const PinholeCamera& lc, const PinholeCamera& rc) const;
  void computeTargets(StereoResult& r) const;

  StereoCalibration calibration_;
  StereoRectification rectification_;
  StereoOptions options_;
  cv::Mat raw_background_left_, raw_background_right_;
  double background_noise_ = 0.0;
  struct Detectors;
  std::unique_ptr<Detectors> detectors_;
};

}  // namespace fj::core
