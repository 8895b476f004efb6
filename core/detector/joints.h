// Stage 4: finger vectors and the joints on them, plus the thumb's centre-line model.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "detector/detection_result.h"
#include "detector/detector_options.h"
#include "detector/hand_frame.h"
#include "detector/tips_gaps.h"

namespace fj::core {

struct JointsResult {
  std::array<FingerResult, kFingerCount> fingers;  // processing px
  float finger_width = 0.f;                        // middle finger across its PIP, processing px
  // The webs between neighbouring fingers (thumb-index as found by the tips stage; the others
  // followed from the notch along the dark line between the fingers), proc px, and those paths.
  std::array<cv::Point2f, kGapCount> gaps;
  std::array<std::vector<cv::Point2f>, kGapCount> web_paths;
  // The traced boundaries of each long finger (thumb: empty), proc px, for overlays and tests.
  std::array<std::vector<cv::Point2f>, kFingerCount> left_boundary, right_boundary;
};

// Places tip, DIP, PIP and MCP on every finger. Long fingers: the finger vector runs from the tip
// along the centre line of the finger's two edges (midpoints of matched cross-sections) to the
// level of its gaps; joints lie at the JointOptions ratios of that length. Thumb: its centre line
// is traced from the tip by maximising the distance to the hand edge across it (the improved thumb
// model of Iversen et al.), and IP and MCP lie at fixed multiples of the finger width along it.
// `tg` must be valid.
JointsResult placeJoints(const TipsGaps& tg, const HandFrame& frame, const cv::Mat& grey,
                         const JointOptions& options);

// The hand's finger width (FW, the middle finger across its PIP) from the long fingers' band
// widths measured across their PIPs (`widths[1..4]`, index..little, px; 0 where a finger has no
// band), given the current estimate `fw`: the middle finger's width, unless it spans two fingers
// (more than 1.4 times the lower median of its neighbours' widths, each scaled to the middle
// finger) or is implausible against `fw` (outside 0.5-1.6 of it); then the neighbours' scaled
// median; `fw` when nothing is plausible.
float handFingerWidth(const std::array<float, kFingerCount>& widths, float fw);

}  // namespace fj::core
