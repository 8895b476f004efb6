// Stage 1: background model and segmentation by rate of change (the paper's equation 1).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "detector/background.h"
#include "detector/detector_options.h"
#include "detector/types.h"

namespace fj::core {

// Integer decimation factor for a frame of this width: frames are processed at about
// `processing_width_px` (never upsampled). 400 -> 1, 640 -> 2 (320), 1024 -> 3 (341), 1280 -> 3.
int processingScale(int frame_width, const SegmentationOptions& options);

// Decimates by an integer factor with area averaging, the same bit for bit as OpenCV's INTER_AREA
// integer path (the frame is cropped by fewer than `scale` px on the right and bottom). Returns
// `bgr` itself for scale 1. `bgr` is CV_8UC3; scale at most 16.
cv::Mat decimate(const cv::Mat& bgr, int scale);

// Per-channel classification table for the rate-of-change test, built once per options.
// Entry [a * 256 + b] (a: frame, b: table) holds in its low byte |a - b| when
// r = (max(a,b) + offset) / (min(a,b) + offset) > t, else 0, and bit 8 set when r > t_core. The
// paper keeps the channel value where C_a / C_b > t; keeping the size of the change instead makes
// the same test work on a light table (hand darker) and a dark one (hand brighter). No division per
// pixel.
class RateOfChangeLut {
 public:
  static constexpr unsigned short kCoreBit = 0x100;
  RateOfChangeLut() = default;
  explicit RateOfChangeLut(const SegmentationOptions& options);
  bool matches(const SegmentationOptions& o) const {
    return o.ratio_threshold == t_ && o.core_ratio_threshold == t_core_ &&
           o.ratio_offset == offset_;
  }
  const unsigned short* data() const { return table_.data(); }

 private:
  double t_ = 0.0, t_core_ = 0.0, offset_ = -1.0;
  std::vector<unsigned short> table_;
};

struct SegmentationResult {
  bool found = false;
  std::optional<Reason> reason;  // why nothing was found (NoForeground, HandTooSmall)
  cv::Mat change;                // CV_8U summed change per pixel (the paper's grey image), proc px
  cv::Mat raw_mask;              // CV_8U 0/255 after the threshold and the median fill
  cv::Mat core_mask;             // CV_8U 0/255 certain hand (core ratio), the refinement's seed
  cv::Mat mask;                  // CV_8U 0/255 the hand object: largest component, holes filled
  std::vector<cv::Point> contour;  // outer contour of `mask`, proc px, every boundary pixel
  double area_px = 0.0;            // area of `mask`, proc px^2
  double change_threshold = 0.0;   // the min_change actually used after the noise adjustment
};

// Segments the hand in `small_bgr` (processing scale) against `table` (same size). `lut` must
// match options.ratio_threshold / ratio_offset. Throws Error(SizeMismatch) if the sizes differ.
SegmentationResult segmentHand(const cv::Mat& small_bgr, const TableModel& table,
                               const RateOfChangeLut& lut, const SegmentationOptions& options);

}  // namespace fj::core
