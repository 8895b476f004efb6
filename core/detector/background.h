// The empty-table frame the segmentation compares against, stored or estimated from the image.
#pragma once

#include <opencv2/core.hpp>

namespace fj::core {

// Averages frames of the empty table to beat sensor noise (the paper stores one such frame).
// Frames must all have the same size; they are converted to BGR8 first.
class BackgroundAccumulator {
 public:
  // Adds one frame. Throws Error(SizeMismatch) when its size differs from the first frame's and
  // Error(ImageUnsupported) for formats toBgr8 refuses.
  void add(const cv::Mat& frame);
  int count() const { return count_; }
  // The mean frame, BGR8. Empty when no frame was added.
  cv::Mat mean() const;
  // Per-pixel temporal standard deviation averaged over the frame and the channels, in grey
  // levels: the sensor noise the segmentation must stay above. 0 with fewer than two frames.
  double noiseSigma() const;
  void reset();

 private:
  cv::Mat sum_;     // CV_64FC3
  cv::Mat sum_sq_;  // CV_64FC3
  int count_ = 0;
};

// A model of the empty table at processing scale.
struct TableModel {
  cv::Mat image;             // BGR8, processing size
  double noise_sigma = 2.0;  // per-channel noise of a frame against this model, grey levels
  bool estimated = false;    // true when estimated from the frame itself (no stored frame)
};

// Estimates the empty table from the frame itself: a smooth quadratic surface per channel fitted
// robustly (iteratively reweighted, outliers beyond 3 sigma dropped) to a band along the image
// border, so that a forearm entering from one edge does not bias it. `border_fraction` is the band
// width as a fraction of the shorter side. Works on lighting gradients and coloured tables; assumes
// most of the border shows the table.
TableModel estimateTableFromBorder(const cv::Mat& small_bgr, double border_fraction);

}  // namespace fj::core
