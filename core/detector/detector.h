// The finger joint detector: the five stages of Iversen et al. run on one frame.
#pragma once

#include <opencv2/core.hpp>

#include "detector/background.h"
#include "detector/detection_result.h"
#include "detector/detector_options.h"
#include "detector/hand_frame.h"
#include "detector/segmentation.h"
#include "detector/tips_gaps.h"

namespace fj::core {

// Intermediate products of one detection, for tests, overlays and debugging (processing px).
struct DetectionTrace {
  cv::Mat small;  // the decimated frame
  cv::Mat grey;   // its grey levels, CV_32F, lightly smoothed (valleys and creases are found in it)
  TableModel table;
  SegmentationResult segmentation;
  HandFrame frame;
  TipsGaps tips_gaps;
};

// Not thread-safe: one Detector per thread (it keeps caches between frames). Cheap to copy.
class Detector {
 public:
  // Throws Error(InvalidOptions) when `options` fail check().
  explicit Detector(const DetectorOptions& options = {});

  void setOptions(const DetectorOptions& options);  // validates; throws Error(InvalidOptions)
  const DetectorOptions& options() const { return options_; }

  // The stored empty-table frame (any format toBgr8 accepts; throws Error as toBgr8 does). Frames
  // of another size are reported as errors (BackgroundSizeMismatch). An empty Mat clears it;
  // without it the table is estimated from each frame's border.
  void setBackground(const cv::Mat& background, double noise_sigma = 0.0);
  bool hasBackground() const { return !background_.empty(); }
  const cv::Mat& background() const { return background_; }

  // Runs all stages. Never throws for bad frames: they give Status::Error with a reason and
  // message.
  DetectionResult detect(const cv::Mat& frame, DetectionTrace* trace = nullptr);

 private:
  DetectorOptions options_;
  cv::Mat background_;  // BGR8, full size
  double background_noise_ = 0.0;
  cv::Mat background_small_;  // decimated at background_scale_
  int background_scale_ = 0;
  RateOfChangeLut lut_;
};

// Maps a processing-scale position to image px of the full frame (pixel centres are aligned).
inline cv::Point2f toImagePx(cv::Point2f p, int scale) {
  const float s = static_cast<float>(scale);
  return {(p.x + 0.5f) * s - 0.5f, (p.y + 0.5f) * s - 0.5f};
}

}  // namespace fj::core
