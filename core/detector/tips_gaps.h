// Stage 3: fingertips from the hand contour and its convex hull, the gaps between neighbouring
// fingers by a search along the hand edge, the thumb and so the handedness.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "detector/detector_options.h"
#include "detector/hand_frame.h"
#include "detector/segmentation.h"
#include "detector/types.h"

namespace fj::core {

struct TipsGaps {
  bool valid = false;
  std::optional<Reason> reason;
  std::vector<cv::Point2f> contour;     // smoothed contour, proc px, starting on the forearm side
  std::vector<unsigned char> excluded;  // per point of `contour`: image edge or forearm
  std::vector<cv::Point2f> candidates;  // every fingertip candidate found, proc px
  std::array<int, kFingerCount> tip_at{};  // index into `contour`, thumb..little
  std::array<cv::Point2f, kFingerCount> tips;
  std::array<float, kFingerCount> tip_confidence{};
  std::array<int, kGapCount> gap_at{};      // index into `contour` of the edge point of each gap
  std::array<cv::Point2f, kGapCount> gaps;  // thumb-index, index-middle, middle-ring, ring-little
  std::array<float, kGapCount> gap_confidence{};
  std::array<bool, kGapCount> gap_extended{};  // fingers touch: the gap was traced along the valley
  std::array<std::vector<cv::Point2f>, kGapCount>
      split;                      // traced valley, from the notch to the gap
  double finger_width = 0.0;      // first estimate of the finger width, proc px
  double thumb_confidence = 0.0;  // how clearly one end tip is the thumb, [0, 1]
  Handedness hand = Handedness::Unknown;
  bool contour_reversed = false;  // thumb..little runs against the contour's index direction
};

// `grey` is the processing-scale frame as smoothed CV_32F grey levels (the valley between touching
// fingers is traced in it).
TipsGaps findTipsAndGaps(const cv::Mat& grey, const SegmentationResult& seg, const HandFrame& frame,
                         const TipsGapsOptions& options, const HandFrameOptions& frame_options);

// Handedness from the thumb's side (dorsal view, palm down unless `palm_faces_camera`):
// in image coordinates (y down), a right hand seen from the back has its thumb on the left when the
// fingers point up, i.e. cross(finger direction, thumb - centre) < 0.
Handedness handednessFromThumb(cv::Point2f centre, cv::Point2f finger_direction,
                               cv::Point2f thumb_tip, bool palm_faces_camera);

}  // namespace fj::core
