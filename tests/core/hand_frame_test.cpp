// Stage 2: centre, rotation and wrist of constructed hands.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/geometry_util.h"
#include "detector/hand_frame.h"
#include "detector/segmentation.h"
#include "synthetic_hand.h"

namespace fj::core {
namespace {

using test::drawSyntheticHand;
using test::SyntheticHandOptions;

SegmentationResult segment(const test::SyntheticHand& h) {
  const SegmentationOptions o;
  TableModel t;
  t.image = h.background;
  t.noise_sigma = 1.5;
  return segmentHand(h.image, t, RateOfChangeLut(o), o);
}

TEST(HandFrame, PrincipalAxesOfAnEllipse) {
  cv::Mat mask = cv::Mat::zeros(300, 400, CV_8U);
  cv::ellipse(mask, cv::Point(200, 150), cv::Size(90, 30), 30.0, 0, 360, cv::Scalar(255),
              cv::FILLED);
  cv::Point2f c, main, minor;
  double sd_main = 0, sd_minor = 0;
  ASSERT_TRUE(principalAxes(mask, c, main, minor, sd_main, sd_minor));
  EXPECT_NEAR(c.x, 200.f, 0.5f);
  EXPECT_NEAR(c.y, 150.f, 0.5f);
  // 30 degrees (image y down), sign free.
  EXPECT_NEAR(std::abs(main.x * std::cos(CV_PI / 6) + main.y * std::sin(CV_PI / 6)), 1.0, 1e-3);
  EXPECT_NEAR(dot(main, minor), 0.f, 1e-5f);
  EXPECT_NEAR(sd_main / sd_minor, 3.0, 0.1);  // a uniform ellipse: sd = semi-axis / 2
  EXPECT_FALSE(principalAxes(cv::Mat::zeros(10, 10, CV_8U), c, main, minor, sd_main, sd_minor));
  // The centre is that of OpenCV's binary moments to the last bit, for any non-zero value.
  mask.setTo(7, mask);
  const cv::Moments m = cv::moments(mask, true);
  ASSERT_TRUE(principalAxes(mask, c, main, minor, sd_main, sd_minor));
  EXPECT_EQ(c.x, static_cast<float>(m.m10 / m.m00));
  EXPECT_EQ(c.y, static_cast<float>(m.m01 / m.m00));
}

TEST(HandFrame, ForearmFromTheEdgeIsCutAtTheWrist) {
  const auto h = drawSyntheticHand();
  const SegmentationResult seg = segment(h);
  ASSERT_TRUE(seg.found);
  const HandFrame f = estimateHandFrame(seg, HandFrameOptions{});
  ASSERT_TRUE(f.valid);
  EXPECT_TRUE(f.forearm_at_border);
  EXPECT_TRUE(f.wrist_cut);
  EXPECT_FALSE(f.hand_touches_border);
  // The wrist line lies on the forearm side of the palm, and the forearm is gone from the mask.
  const cv::Point2f wrist = 0.5f * (f.wrist_a + f.wrist_b);
  EXPECT_LT(wrist.y, h.wrist.y + 0.5 * h.fw);
  EXPECT_EQ(cv::countNonZero(f.hand_mask.row(0)), 0);
  EXPECT_GT(cv::countNonZero(seg.mask.row(0)), 0);
  // The palm: its inscribed circle lies in the palm, a couple of finger widths in radius.
  EXPECT_GT(f.palm_radius, 1.6 * h.fw);
  EXPECT_LT(f.palm_radius, 2.6 * h.fw);
  EXPECT_LT(cv::norm(f.palm_centre - h.mcp[2]), 3.0 * h.fw);
}

TEST(HandFrame, MainAxisPointsTowardsTheFingersInEveryOrientation) {
  for (double angle : {0.0, 90.0, 180.0, 270.0, 35.0}) {
    SyntheticHandOptions o;
    o.angle_deg = angle;
    o.centre = {200.f, 130.f};
    o.finger_width = 22.0;
    const auto h = drawSyntheticHand(o);
    const SegmentationResult seg = segment(h);
    ASSERT_TRUE(seg.found) << angle;
    const HandFrame f = estimateHandFrame(seg, HandFrameOptions{});
    ASSERT_TRUE(f.valid) << angle;
    const cv::Point2f towards = normalized(h.tip[2] - h.wrist);
    EXPECT_GT(dot(f.axis_main, towards), 0.9f) << angle;
    EXPECT_NEAR(dot(f.axis_main, f.axis_minor), 0.f, 1e-5f);
    EXPECT_NEAR(cross(f.axis_main, f.axis_minor), 1.f, 1e-5f);  // minor = main turned +90 deg
  }
}

TEST(HandFrame, WithoutForearmTheGapsTellTheFingerSide) {
  SyntheticHandOptions o;
  o.forearm = false;
  o.centre = {200.f, 120.f};
  const auto h = drawSyntheticHand(o);
  const SegmentationResult seg = segment(h);
  ASSERT_TRUE(seg.found);
  const HandFrame f = estimateHandFrame(seg, HandFrameOptions{});
  ASSERT_TRUE(f.valid);
  EXPECT_FALSE(f.forearm_at_border);
  EXPECT_FALSE(f.wrist_cut);
  EXPECT_GT(dot(f.axis_main, normalized(h.tip[2] - h.mcp[2])), 0.9f);
}

TEST(HandFrame, BlobWithoutFingersOrForearmHasNoWrist) {
  cv::Mat bg(300, 400, CV_8UC3, cv::Scalar(220, 222, 225));
  cv::Mat img = bg.clone();
  cv::ellipse(img, cv::Point(200, 150), cv::Size(90, 60), 20.0, 0, 360, cv::Scalar(110, 140, 190),
              cv::FILLED);
  const SegmentationOptions so;
  TableModel t;
  t.image = bg;
  const SegmentationResult seg = segmentHand(img, t, RateOfChangeLut(so), so);
  ASSERT_TRUE(seg.found);
  const HandFrame f = estimateHandFrame(seg, HandFrameOptions{});
  EXPECT_FALSE(f.valid);
  ASSERT_TRUE(f.reason.has_value());
  EXPECT_EQ(*f.reason, Reason::WristNotFound);
}

TEST(HandFrame, HandLeavingTheImageIsReported) {
  SyntheticHandOptions o;
  o.centre = {200.f, 190.f};  // the middle fingertip far beyond the bottom edge
  const auto h = drawSyntheticHand(o);
  const SegmentationResult seg = segment(h);
  ASSERT_TRUE(seg.found);
  const HandFrame f = estimateHandFrame(seg, HandFrameOptions{});
  ASSERT_TRUE(f.valid);
  EXPECT_TRUE(f.hand_touches_border);
}

}  // namespace
}  // namespace fj::core
