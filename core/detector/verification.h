// Stage 5: verification. Rejects hands whose joints are anatomically implausible, and says why.
#pragma once

#include <vector>

#include "detector/detector_options.h"
#include "detector/hand_frame.h"
#include "detector/joints.h"
#include "detector/segmentation.h"
#include "detector/types.h"

namespace fj::core {

// Features: every joint inside the hand area; distances of tips and MCPs to the palm centre;
// neighbouring MCPs apart; finger vectors not crossing; neighbouring long fingers not fanned out
// beyond max_finger_spread_deg, nor the thumb from the index beyond max_thumb_spread_deg; finger
// length proportions (the little finger shorter than the index) and widths plausible. Returns the
// reasons (each at most once, in the order above); empty means accepted. All inputs in proc px.
std::vector<Reason> verifyHand(const JointsResult& joints, const HandFrame& frame,
                               const SegmentationResult& seg, const VerificationOptions& options);

}  // namespace fj::core
