// Patient guidance from a stream of detections. The platform moves the robot only when several
// consecutive detections give the same joints: any movement beyond the tolerance resets the hold
// timer (as in Iversen et al.), and so does a frame without a valid detection.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "detector/detection_result.h"
#include "detector/types.h"

namespace fj::core {

enum class GuidanceState {
  NoHand,         // nothing in the view
  PartlyOutside,  // a part of the hand is outside the working area or the image
  WrongHand,      // the other hand than the one expected for this scan
  NotAccepted,    // a hand, but the detection was rejected (fingers not spread...): see reasons
  Moving,         // detected, but moved beyond the tolerance since the last frame(s)
  HoldingStill,   // detected and still; progress counts up to the hold time
  Stable          // still for the hold time and enough frames: the joint set may be scanned
};

std::string_view toString(GuidanceState s);

struct StabilityOptions {
  double tolerance_px = 6.0;  // largest joint movement that still counts as still, image px
  double tolerance_mm = 3.0;  // the same for 3D joints (stereo), mm
  double hold_time_s = 2.0;   // how long the hand must stay still
  int min_frames = 5;         // and in at least this many consecutive detections
  std::optional<Handedness> expected_hand;  // the hand this scan is for (unset: either)
  cv::Rect2f working_area;                  // image px; empty means the whole image

  // Throws Error(InvalidOptions) naming the field.
  void check() const;
};

// The state of one compared joint (one slot of the JointSet) in one frame. A joint is only as
// settled as the hand: it is Stable when the hand is, and when its own position was measured in
// enough frames of the hold (a joint a stereo pair measures only now and then keeps settling,
// since its average rests on few frames).
enum class JointStability {
  Unmeasured,  // not measured in this frame (a NaN slot; stereo: the joint is not usable)
  Settling,    // measured; the hand is still not held for the hold time, or this joint was measured
               // in fewer than min_frames frames of the hold
  Stable       // measured; the hand is stable and this joint was measured in at least min_frames
               // frames of the hold
};

std::string_view toString(JointStability s);

// The joints compared between frames: tip, PIP and MCP of each finger (and DIP where present), in
// image px (z = 0) or in mm (3D). A 3D set has a fixed slot per joint and NaN in the slots of
// joints not measured in that frame (which joints a stereo pair measures varies from frame to
// frame with a still hand): two sets are compared on the joints both measured, and they must
// share at least half of the current set's joints, else the hand counts as moved. A joint first
// measured during a hold is compared from then on against the position it appeared at.
struct JointSet {
  std::vector<cv::Point3f> points;
  bool three_d = false;
};

// Extracts the compared joints of a detection with joints (image px, z = 0).
JointSet jointSetOf(const DetectionResult& result);

struct StabilityUpdate {
  GuidanceState state = GuidanceState::NoHand;
  std::vector<Reason> reasons;  // for NotAccepted (from the detector) and WrongHand
  double held_s = 0.0;          // time held still so far
  double progress = 0.0;        // held_s / hold_time, in [0, 1]
  int still_frames = 0;
  double motion = 0.0;         // largest joint movement against the reference, px or mm
  bool entered = false;        // a hand appeared in this frame after frames without one
  bool became_stable = false;  // this frame completed the hold
  bool lost_stable = false;    // this frame ended a stable period (moved, left, rejected)
  JointSet stable_joints;      // the averaged joint set, set when became_stable (each slot over
                               // the frames that measured it; NaN if none did)
  // One state per slot of this frame's compared joint set (stereo: stereoJointIds() order); empty
  // when the frame was not compared (no hand, wrong hand, partly outside, rejected, no joints).
  std::vector<JointStability> joints;
};

class StabilityMonitor {
 public:
  explicit StabilityMonitor(const StabilityOptions& options = {});
  void setOptions(const StabilityOptions& options);  // validates; resets the hold
  const StabilityOptions& options() const { return options_; }

  // One detection at time `t_s` (seconds, monotonic). `joints_3d`, when given, replaces the 2D
  // joints for the motion test (tolerance_mm); a detection valid in only one stereo image is passed
  // as a result without joints and counts as movement.
  StabilityUpdate update(const DetectionResult& result, double t_s,
                         const JointSet* joints_3d = nullptr);
  void reset();
  GuidanceState state() const { return state_; }

 private:
  StabilityUpdate interrupt(GuidanceState state, std::vector<Reason> reasons);

  StabilityOptions options_;
  GuidanceState state_ = GuidanceState::NoHand;
  bool had_hand_ = false;
  JointSet reference_;            // the first joint set of the current hold
  std::vector<cv::Point3f> sum_;  // running sum of the joint sets held, per slot
  std::vector<int> counts_;       // how many frames measured each slot
  int frames_ = 0;
  double start_s_ = 0.0;
};

}  // namespace fj::core
