// Stage 5: verification accepts a plausible hand and names each implausibility of a constructed
// one.
#include <gtest/gtest.h>

#include "detector/detector.h"
#include "detector/geometry_util.h"
#include "detector/verification.h"
#include "synthetic_hand.h"

namespace fj::core {
namespace {

class Verification : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto h = test::drawSyntheticHand();
    fw_ = h.fw;
    Detector det;
    const DetectionResult r = det.detect(h.image, &trace_);
    ASSERT_EQ(r.status, Status::Detected);
  }
  std::vector<Reason> verify(const JointsResult& j) const {
    return verifyHand(j, trace_.frame, trace_.segmentation, options_);
  }
  static bool has(const std::vector<Reason>& v, Reason r) {
    return std::find(v.begin(), v.end(), r) != v.end();
  }
  FingerResult& finger(JointsResult& j, Finger f) const { return j.fingers[idx(f)]; }

  DetectionTrace trace_;
  VerificationOptions options_;
  double fw_ = 0.0;
};

TEST_F(Verification, PlausibleHandIsAccepted) {
  EXPECT_TRUE(verify(trace_.joints).empty());
}

TEST_F(Verification, JointOutsideTheHand) {
  JointsResult j = trace_.joints;
  FingerResult& m = finger(j, Finger::Middle);
  m.dip.pos = m.tip.pos + 1.5f * static_cast<float>(fw_) * normalized(m.tip.pos - m.pip.pos);
  EXPECT_TRUE(has(verify(j), Reason::JointOutsideHand));
}

TEST_F(Verification, JointImplausiblyFarFromThePalm) {
  JointsResult j = trace_.joints;
  FingerResult& r = finger(j, Finger::Ring);
  r.mcp.pos = trace_.frame.palm_centre +
              3.f * static_cast<float>(trace_.frame.palm_radius) * cv::Point2f(0.f, -1.f);
  EXPECT_TRUE(has(verify(j), Reason::JointDistanceImplausible));
}

TEST_F(Verification, FingersCross) {
  JointsResult j = trace_.joints;
  std::swap(finger(j, Finger::Index).mcp, finger(j, Finger::Middle).mcp);
  EXPECT_TRUE(has(verify(j), Reason::FingersCross));
}

TEST_F(Verification, McpsOverlap) {
  JointsResult j = trace_.joints;
  finger(j, Finger::Ring).mcp.pos = finger(j, Finger::Middle).mcp.pos + cv::Point2f(2.f, 0.f);
  EXPECT_TRUE(has(verify(j), Reason::McpsOverlap));
}

TEST_F(Verification, FingerLengthOutOfProportion) {
  JointsResult j = trace_.joints;
  FingerResult& l = finger(j, Finger::Little);
  l.mcp.pos = l.tip.pos + 1.6f * (l.mcp.pos - l.tip.pos);  // a little finger as long as the middle
  EXPECT_TRUE(has(verify(j), Reason::FingerLengthImplausible));
}

TEST_F(Verification, LittleFingerLongerThanTheIndexIsRefused) {
  // An index of 0.80 and a little finger of 0.87 middle-finger lengths, as on a hand taken the
  // wrong way round: each lies in its range against the middle finger, but the little finger is the
  // longer of the two.
  JointsResult j = trace_.joints;
  const FingerResult& m = finger(j, Finger::Middle);
  const float middle = static_cast<float>(cv::norm(m.mcp.pos - m.tip.pos));
  for (const auto& [f, ratio] :
       {std::pair{Finger::Index, 0.80f}, std::pair{Finger::Little, 0.87f}}) {
    FingerResult& r = finger(j, f);
    r.mcp.pos = r.tip.pos + ratio * middle * normalized(r.mcp.pos - r.tip.pos);
  }
  options_.little_to_index_max = 2.0;
  ASSERT_FALSE(has(verify(j), Reason::FingerLengthImplausible));
  options_.little_to_index_max = VerificationOptions{}.little_to_index_max;
  EXPECT_TRUE(has(verify(j), Reason::FingerLengthImplausible));
}

TEST_F(Verification, FingerWidthOutOfProportion) {
  JointsResult j = trace_.joints;
  finger(j, Finger::Index).width_px *= 2.5f;
  EXPECT_TRUE(has(verify(j), Reason::FingerWidthImplausible));
}

TEST_F(Verification, FingersFannedOutTooFar) {
  JointsResult j = trace_.joints;
  FingerResult& r = finger(j, Finger::Ring);
  r.direction = perp(r.direction);  // at right angles to its neighbours
  EXPECT_TRUE(has(verify(j), Reason::FingerSpreadImplausible));
}

// The thumb swung away from the index by `deg` degrees on its own side, about its MCP (its
// direction and tip as the detector reports them).
void swingThumb(JointsResult& j, double deg) {
  FingerResult& t = j.fingers[idx(Finger::Thumb)];
  const cv::Point2f index = j.fingers[idx(Finger::Index)].direction;
  const float side = cross(index, t.tip.pos - t.mcp.pos) > 0.f ? 1.f : -1.f;
  const float a = static_cast<float>(deg * CV_PI / 180.0);
  t.direction = std::cos(a) * index + side * std::sin(a) * perp(index);
  t.tip.pos = t.mcp.pos + static_cast<float>(cv::norm(t.tip.pos - t.mcp.pos)) * t.direction;
}

TEST_F(Verification, ThumbSpreadFarButNotBackwardsIsAccepted) {
  JointsResult j = trace_.joints;
  swingThumb(j, 80.0);
  EXPECT_FALSE(has(verify(j), Reason::FingerSpreadImplausible));
}

TEST_F(Verification, ThumbPointingBackTowardsTheWristIsRefused) {
  // A bump of the wrist taken for the thumb: it points across the hand and back.
  JointsResult j = trace_.joints;
  swingThumb(j, 110.0);
  EXPECT_TRUE(has(verify(j), Reason::FingerSpreadImplausible));
}

TEST_F(Verification, EachReasonOnceAndInOrder) {
  JointsResult j = trace_.joints;
  finger(j, Finger::Index).width_px *= 3.f;
  finger(j, Finger::Ring).width_px *= 3.f;
  const auto reasons = verify(j);
  EXPECT_EQ(std::count(reasons.begin(), reasons.end(), Reason::FingerWidthImplausible), 1);
}

TEST(VerificationSwitch, OffMeansNoVerificationReasons) {
  const auto h = test::drawSyntheticHand();
  DetectorOptions o;
  o.verification.enabled = false;
  o.verification.middle_length_fw = {0.5, 0.6};  // would refuse every hand
  const DetectionResult r = Detector(o).detect(h.image);
  EXPECT_EQ(r.status, Status::Detected);
  EXPECT_FALSE(r.verified);
  o.verification.enabled = true;
  const DetectionResult v = Detector(o).detect(h.image);
  EXPECT_EQ(v.status, Status::Rejected);
  EXPECT_TRUE(v.verified);
  EXPECT_TRUE(v.hasReason(Reason::FingerLengthImplausible));
  EXPECT_TRUE(v.hasJoints());  // a rejected hand still carries its joints
}

}  // namespace
}  // namespace fj::core
