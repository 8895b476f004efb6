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
};

// Places tip, DIP, PIP and MCP on every finger. Long fingers: the finger vector runs from the tip
// along the centre line of the finger's two edges (midpoints of matched cross-sections) to the
// level of its gaps; joints lie at the JointOptions ratios of that length. Thumb: its centre line
// is traced from the tip by maximising the distance to the hand edge across it (the improved thumb
// model of Iversen et al.), and IP and MCP lie at fixed multiples of the finger width along it.
// `tg` must be valid.
JointsResult placeJoints(const TipsGaps& tg, const HandFrame& frame, const cv::Mat& grey,
                         const JointOptions& options);

}  // namespace fj::core
