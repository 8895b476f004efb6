// The stability monitor on scripted detection streams.
#include <gtest/gtest.h>

#include <limits>

#include "detector/errors.h"
#include "stability/stability_monitor.h"

namespace fj::core {
namespace {

DetectionResult hand(float dx = 0.f, Handedness side = Handedness::Right) {
  DetectionResult r;
  r.status = Status::Detected;
  r.hand = side;
  for (int f = 0; f < kFingerCount; ++f) {
    FingerResult& fr = r.fingers[f];
    const float x = 100.f + 30.f * static_cast<float>(f) + dx;
    fr.tip = {{x, 50.f}, 1.f, true};
    fr.pip = {{x, 100.f}, 1.f, true};
    fr.mcp = {{x, 150.f}, 1.f, true};
  }
  return r;
}

DetectionResult noHand() {
  DetectionResult r;
  r.status = Status::NoHand;
  return r;
}

StabilityOptions opts() {
  StabilityOptions o;
  o.tolerance_px = 5.0;
  o.hold_time_s = 1.0;
  o.min_frames = 5;
  return o;
}

TEST(Stability, NoHandThenHoldingThenStable) {
  StabilityMonitor m(opts());
  EXPECT_EQ(m.update(noHand(), 0.0).state, GuidanceState::NoHand);
  auto u = m.update(hand(), 0.1);
  EXPECT_TRUE(u.entered);
  EXPECT_EQ(u.state, GuidanceState::HoldingStill);
  bool became = false;
  for (int i = 2; i <= 12; ++i) {
    u = m.update(hand(i % 2 ? 1.f : -1.f), 0.1 * i);  // 1 px tremor, within tolerance
    if (u.became_stable) {
      became = true;
      EXPECT_NEAR(u.held_s, 1.0, 0.11);
      EXPECT_EQ(u.stable_joints.points.size(), 15u);
    }
  }
  EXPECT_TRUE(became);
  EXPECT_EQ(u.state, GuidanceState::Stable);
  EXPECT_DOUBLE_EQ(u.progress, 1.0);
}

TEST(Stability, MovementResetsTheHoldTimer) {
  StabilityMonitor m(opts());
  for (int i = 0; i < 5; ++i) m.update(hand(), 0.1 * i);
  auto u = m.update(hand(20.f), 0.5);  // jumps 20 px
  EXPECT_EQ(u.state, GuidanceState::Moving);
  EXPECT_NEAR(u.motion, 20.0, 1e-4);
  EXPECT_DOUBLE_EQ(u.held_s, 0.0);
  u = m.update(hand(20.f), 0.6);
  EXPECT_EQ(u.state, GuidanceState::HoldingStill);
  EXPECT_NEAR(u.held_s, 0.1, 1e-9);
}

TEST(Stability, SlowDriftBeyondToleranceResets) {
  StabilityMonitor m(opts());
  GuidanceState last = GuidanceState::NoHand;
  bool reset_seen = false;
  for (int i = 0; i < 20; ++i) {
    const auto u = m.update(hand(1.f * static_cast<float>(i)), 0.1 * i);  // 1 px per frame drift
    if (u.state == GuidanceState::Moving) reset_seen = true;
    EXPECT_NE(u.state, GuidanceState::Stable);
    last = u.state;
  }
  EXPECT_TRUE(reset_seen);
  (void)last;
}

TEST(Stability, NeedsEnoughFramesNotOnlyTime) {
  StabilityMonitor m(opts());
  m.update(hand(), 0.0);
  auto u = m.update(hand(), 5.0);  // long gap but only two frames
  EXPECT_EQ(u.state, GuidanceState::HoldingStill);
  EXPECT_FALSE(u.became_stable);
}

TEST(Stability, StableLostOnMovementAndOnRejection) {
  StabilityMonitor m(opts());
  for (int i = 0; i <= 12; ++i) m.update(hand(), 0.1 * i);
  ASSERT_EQ(m.state(), GuidanceState::Stable);
  auto u = m.update(hand(10.f), 1.3);
  EXPECT_TRUE(u.lost_stable);
  EXPECT_EQ(u.state, GuidanceState::Moving);
  for (int i = 14; i <= 30; ++i) m.update(hand(10.f), 0.1 * i);
  ASSERT_EQ(m.state(), GuidanceState::Stable);
  DetectionResult rejected = hand(10.f);
  rejected.status = Status::Rejected;
  rejected.reasons = {Reason::FingersCross};
  u = m.update(rejected, 3.1);
  EXPECT_TRUE(u.lost_stable);
  EXPECT_EQ(u.state, GuidanceState::NotAccepted);
  ASSERT_EQ(u.reasons.size(), 1u);
  EXPECT_EQ(u.reasons[0], Reason::FingersCross);
}

TEST(Stability, WrongHandAndPartlyOutside) {
  StabilityOptions o = opts();
  o.expected_hand = Handedness::Left;
  o.working_area = cv::Rect2f(0, 0, 200, 200);
  StabilityMonitor m(o);
  EXPECT_EQ(m.update(hand(0.f, Handedness::Right), 0.0).state, GuidanceState::WrongHand);
  // Joints of the little finger at x = 220 lie outside the 200 px wide working area.
  EXPECT_EQ(m.update(hand(0.f, Handedness::Left), 0.1).state, GuidanceState::PartlyOutside);
  DetectionResult border = hand(-90.f, Handedness::Left);
  border.hand_touches_border = true;
  EXPECT_EQ(m.update(border, 0.2).state, GuidanceState::PartlyOutside);
  EXPECT_EQ(m.update(hand(-90.f, Handedness::Left), 0.3).state, GuidanceState::HoldingStill);
}

TEST(Stability, ThreeDJointsUseTheMillimetreTolerance) {
  StabilityMonitor m(opts());
  JointSet a;
  a.three_d = true;
  a.points = {{0, 0, 0}, {10, 0, 0}};
  JointSet b = a;
  b.points[1].z += 2.f;  // 2 mm: within 3 mm
  JointSet c = a;
  c.points[1].z += 4.f;  // 4 mm: beyond
  EXPECT_EQ(m.update(hand(), 0.0, &a).state, GuidanceState::HoldingStill);
  EXPECT_EQ(m.update(hand(), 0.1, &b).state, GuidanceState::HoldingStill);
  EXPECT_EQ(m.update(hand(), 0.2, &c).state, GuidanceState::Moving);
  JointSet none;
  none.three_d = true;
  EXPECT_EQ(m.update(hand(), 0.3, &none).state, GuidanceState::Moving);  // valid in one image only
}

TEST(Stability, EachThreeDJointSettlesOnItsOwnFrames) {
  StabilityMonitor m(opts());  // hold 1 s, 5 frames
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  JointSet all;
  all.three_d = true;
  all.points = {{0, 0, 0}, {10, 0, 0}, {20, 0, 0}};
  JointSet gap = all;  // the third joint is measured in every other frame only
  gap.points[2] = {kNaN, kNaN, kNaN};
  StabilityUpdate u;
  for (int i = 0; i <= 12; ++i) {
    u = m.update(hand(), 0.1 * i, i % 2 ? &gap : &all);
    ASSERT_EQ(u.joints.size(), 3u);
    if (u.state != GuidanceState::Stable) {
      EXPECT_EQ(u.joints[0], JointStability::Settling) << "frame " << i;
      EXPECT_EQ(u.joints[2], i % 2 ? JointStability::Unmeasured : JointStability::Settling);
    }
  }
  // Stable since frame 10; the third joint was measured in frames 0, 2, ..., 12: 7 >= 5.
  ASSERT_EQ(u.state, GuidanceState::Stable);
  EXPECT_EQ(u.joints[0], JointStability::Stable);
  EXPECT_EQ(u.joints[1], JointStability::Stable);
  EXPECT_EQ(u.joints[2], JointStability::Stable);
  EXPECT_EQ(toString(u.joints[2]), "stable");

  // A fresh hold in which the third joint appears late: the hand becomes stable, that joint
  // keeps settling until it has its own five frames.
  m.reset();
  int stable_frame = -1;
  for (int i = 0; i <= 16; ++i) {
    u = m.update(hand(), 10.0 + 0.1 * i, i < 9 ? &gap : &all);
    if (u.became_stable) stable_frame = i;
    if (u.state == GuidanceState::Stable) {
      EXPECT_EQ(u.joints[0], JointStability::Stable);
      const int measured = i < 9 ? 0 : i - 8;
      EXPECT_EQ(u.joints[2], i < 9          ? JointStability::Unmeasured
                             : measured < 5 ? JointStability::Settling
                                            : JointStability::Stable)
          << "frame " << i;
    }
  }
  EXPECT_EQ(stable_frame, 10);
  EXPECT_EQ(u.joints[2], JointStability::Stable);
  // The late joint is held to where it appeared: moving it alone ends the stable period.
  JointSet late_moved = all;
  late_moved.points[2].y += 5.f;
  u = m.update(hand(), 11.7, &late_moved);
  EXPECT_TRUE(u.lost_stable);
  EXPECT_EQ(u.state, GuidanceState::Moving);
  m.reset();
  for (int i = 0; i <= 12; ++i) u = m.update(hand(), 15.0 + 0.1 * i, &all);
  ASSERT_EQ(u.state, GuidanceState::Stable);

  // Movement starts a new hold: every joint settles again; no hand: no joint states.
  JointSet moved = all;
  moved.points[0].x += 10.f;
  u = m.update(hand(), 20.0, &moved);
  EXPECT_EQ(u.state, GuidanceState::Moving);
  EXPECT_EQ(u.joints[0], JointStability::Settling);
  EXPECT_EQ(u.joints[2], JointStability::Settling);
  EXPECT_TRUE(m.update(noHand(), 20.1).joints.empty());
}

TEST(Stability, InvalidOptionsNameTheField) {
  StabilityOptions o;
  o.min_frames = 0;
  try {
    StabilityMonitor m(o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "stability.min_frames");
  }
}

}  // namespace
}  // namespace fj::core
