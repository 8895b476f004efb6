// The detector end to end on constructed hands, and its refusal of frames it cannot process.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "detector/image_io.h"
#include "synthetic_hand.h"

namespace fj::core {
namespace {

using test::drawSyntheticHand;
using test::SyntheticHand;
using test::SyntheticHandOptions;

double distFw(cv::Point2f a, cv::Point2f b, double fw) {
  return cv::norm(a - b) / fw;
}

// Every joint of every finger within `tol` finger widths of the drawn truth.
void expectJointsNear(const DetectionResult& r, const SyntheticHand& h, double tol) {
  ASSERT_TRUE(r.hasJoints()) << toString(r.status);
  for (int f = 0; f < kFingerCount; ++f) {
    const FingerResult& fr = r.fingers[f];
    EXPECT_LT(distFw(fr.tip.pos, h.tip[f], h.fw), tol) << "tip of finger " << f;
    EXPECT_LT(distFw(fr.pip.pos, h.pip[f], h.fw), tol) << "PIP of finger " << f;
    EXPECT_LT(distFw(fr.mcp.pos, h.mcp[f], h.fw), tol) << "MCP of finger " << f;
  }
}

TEST(Detector, ConstructedHandOnLightTableWithoutBackground) {
  const SyntheticHand h = drawSyntheticHand();
  Detector det;
  const DetectionResult r = det.detect(h.image);
  EXPECT_EQ(r.status, Status::Detected) << (r.reasons.empty() ? "" : toString(r.reasons[0]));
  EXPECT_EQ(r.hand, Handedness::Right);
  EXPECT_TRUE(r.verified);
  EXPECT_NEAR(r.finger_width_px, h.fw, 0.15 * h.fw);
  expectJointsNear(r, h, 0.5);
}

TEST(Detector, ConstructedHandOnDarkTableWithBackground) {
  SyntheticHandOptions o;
  o.dark_table = true;
  o.right_hand = false;
  const SyntheticHand h = drawSyntheticHand(o);
  Detector det;
  det.setBackground(h.background);
  const DetectionResult r = det.detect(h.image);
  EXPECT_EQ(r.status, Status::Detected) << (r.reasons.empty() ? "" : toString(r.reasons[0]));
  EXPECT_EQ(r.hand, Handedness::Left);
  expectJointsNear(r, h, 0.5);
}

TEST(Detector, ConstructedHandWithTouchingFingers) {
  SyntheticHandOptions o;
  o.fingers_touch = true;
  const SyntheticHand h = drawSyntheticHand(o);
  Detector det;
  const DetectionResult r = det.detect(h.image);
  EXPECT_EQ(r.status, Status::Detected) << (r.reasons.empty() ? "" : toString(r.reasons[0]));
  expectJointsNear(r, h, 0.5);
}

TEST(Detector, LargerFrameIsDecimatedAndReportedInItsOwnPixels) {
  SyntheticHandOptions o;
  o.size = {1024, 768};
  o.centre = {512.f, 270.f};
  o.finger_width = 72.0;
  const SyntheticHand h = drawSyntheticHand(o);
  Detector det;
  const DetectionResult r = det.detect(h.image);
  EXPECT_EQ(r.processing_scale, 3);
  EXPECT_EQ(r.image_size, h.image.size());
  EXPECT_EQ(r.status, Status::Detected) << (r.reasons.empty() ? "" : toString(r.reasons[0]));
  expectJointsNear(r, h, 0.5);
}

TEST(Detector, VerificationCanBeSwitchedOff) {
  const SyntheticHand h = drawSyntheticHand();
  DetectorOptions opt;
  opt.verification.enabled = false;
  Detector det(opt);
  const DetectionResult r = det.detect(h.image);
  EXPECT_FALSE(r.verified);
  EXPECT_EQ(r.status, Status::Detected);
  EXPECT_TRUE(r.reasons.empty());
}

TEST(Detector, EmptyTableIsNoHand) {
  const SyntheticHand h = drawSyntheticHand();
  Detector det;
  det.setBackground(h.background);
  const DetectionResult r = det.detect(h.background);
  EXPECT_EQ(r.status, Status::NoHand);
  EXPECT_TRUE(r.hasReason(Reason::NoForeground));
}

TEST(Detector, BackgroundOfAnotherSizeIsAnError) {
  const SyntheticHand h = drawSyntheticHand();
  Detector det;
  det.setBackground(cv::Mat(240, 320, CV_8UC3, cv::Scalar(200, 200, 200)));
  DetectionResult r;
  EXPECT_NO_THROW(r = det.detect(h.image));
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_TRUE(r.hasReason(Reason::BackgroundSizeMismatch));
  EXPECT_NE(r.error_message.find("320x240"), std::string::npos) << r.error_message;
}

TEST(Detector, BadFramesAreErrorsNotExceptions) {
  Detector det;
  const std::vector<std::pair<std::string, cv::Mat>> frames = {
      {"empty", cv::Mat()},
      {"1x1", cv::Mat(1, 1, CV_8UC3, cv::Scalar(0, 0, 0))},
      {"3x8000", cv::Mat(3, 8000, CV_8UC3, cv::Scalar(10, 10, 10))},
      {"float", cv::Mat(300, 400, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5))},
      {"2-channel", cv::Mat(300, 400, CV_8UC2, cv::Scalar(3, 3))},
  };
  for (const auto& [name, frame] : frames) {
    DetectionResult r;
    EXPECT_NO_THROW(r = det.detect(frame)) << name;
    EXPECT_EQ(r.status, Status::Error) << name;
    EXPECT_FALSE(r.reasons.empty()) << name;
    EXPECT_FALSE(r.error_message.empty()) << name;
  }
}

TEST(Detector, GreyAndBgraFramesAreAccepted) {
  const SyntheticHand h = drawSyntheticHand();
  cv::Mat grey, bgra;
  cv::cvtColor(h.image, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(h.image, bgra, cv::COLOR_BGR2BGRA);
  Detector det;
  EXPECT_NE(det.detect(grey).status, Status::Error);
  EXPECT_EQ(det.detect(bgra).status, Status::Detected);
}

TEST(ImageIo, ToGrey8KeepsGreyAndConvertsColourAnd16Bit) {
  const cv::Mat grey(40, 40, CV_8UC1, cv::Scalar(77));
  EXPECT_EQ(toGrey8(grey).data, grey.data);  // no copy
  const cv::Mat bgr(40, 40, CV_8UC3, cv::Scalar(10, 200, 60));
  cv::Mat expected;
  cv::cvtColor(bgr, expected, cv::COLOR_BGR2GRAY);
  EXPECT_EQ(cv::countNonZero(toGrey8(bgr) != expected), 0);
  cv::Mat bgra;
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  EXPECT_EQ(cv::countNonZero(toGrey8(bgra) != expected), 0);
  // 16-bit keeps its scale: full range maps to full range instead of saturating.
  const cv::Mat wide(40, 40, CV_16UC1, cv::Scalar(257 * 200));
  const cv::Mat g = toGrey8(wide);
  ASSERT_EQ(g.type(), CV_8UC1);
  EXPECT_EQ(g.at<unsigned char>(5, 5), 200);
}

TEST(Detector, TraceHoldsEveryStage) {
  const SyntheticHand h = drawSyntheticHand();
  Detector det;
  DetectionTrace trace;
  const DetectionResult r = det.detect(h.image, &trace);
  ASSERT_EQ(r.status, Status::Detected);
  EXPECT_TRUE(trace.segmentation.found);
  EXPECT_TRUE(trace.frame.valid);
  EXPECT_TRUE(trace.tips_gaps.valid);
  EXPECT_GT(trace.joints.finger_width, 0.f);
  EXPECT_GE(r.timing.total_ms, r.timing.preprocessing_ms);
  EXPECT_GE(r.timing.preprocessing_ms, 0.0);
}

}  // namespace
}  // namespace fj::core
