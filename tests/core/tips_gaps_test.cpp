// Stage 3: fingertips, gaps, the thumb and the handedness on constructed hands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/detector.h"
#include "detector/geometry_util.h"
#include "detector/tips_gaps.h"
#include "synthetic_hand.h"

namespace fj::core {
namespace {

using test::drawSyntheticHand;
using test::SyntheticHand;
using test::SyntheticHandOptions;

// Runs the stages up to the tips on a constructed hand.
DetectionTrace traceOf(const SyntheticHand& h, const DetectorOptions& options = {}) {
  Detector det(options);
  DetectionTrace t;
  det.detect(h.image, &t);
  return t;
}

void expectTipsNear(const TipsGaps& tg, const SyntheticHand& h, double tol_fw) {
  ASSERT_TRUE(tg.valid);
  for (int f = 0; f < kFingerCount; ++f)
    EXPECT_LT(cv::norm(tg.tips[f] - h.tip[f]) / h.fw, tol_fw) << "finger " << f;
}

TEST(TipsGaps, FiveTipsAndFourGapsOnASpreadHand) {
  const auto h = drawSyntheticHand();
  const DetectionTrace t = traceOf(h);
  expectTipsNear(t.tips_gaps, h, 0.45);
  EXPECT_EQ(t.tips_gaps.candidates.size(), 5u);
  // The gaps between the long fingers lie between their tips, on the palm side.
  for (int g = 1; g < kGapCount; ++g)
    EXPECT_LT(cv::norm(t.tips_gaps.gaps[g] - h.gap[g]) / h.fw, 0.6) << "gap " << g;
  EXPECT_GT(t.tips_gaps.thumb_confidence, 0.5);
}

TEST(TipsGaps, TouchingFingersStillGiveFiveTipsAndAValleyToTheWeb) {
  SyntheticHandOptions o;
  o.fingers_touch = true;
  const auto h = drawSyntheticHand(o);
  const DetectionTrace t = traceOf(h);
  expectTipsNear(t.tips_gaps, h, 0.45);
  // The outline's notches between touching fingers lie near the tips; the web is found along the
  // crease between them, far towards the palm (where fingers touch the annotators' webs differ by
  // half a finger width).
  for (int g = 1; g < kGapCount; ++g) {
    const cv::Point2f notch = t.tips_gaps.contour[t.tips_gaps.gap_at[g]];
    EXPECT_GT(cv::norm(notch - h.gap[g]) / h.fw, 2.0) << "gap " << g;
    ASSERT_GT(t.joints.web_paths[g].size(), 1u) << "gap " << g;
    EXPECT_GT(cv::norm(t.joints.gaps[g] - notch) / h.fw, 1.5) << "gap " << g;
    EXPECT_LT(cv::norm(t.joints.gaps[g] - h.gap[g]) / h.fw, 0.8) << "gap " << g;
  }
}

TEST(TipsGaps, ThumbSideGivesTheHandednessAndPalmUpFlipsIt) {
  for (bool right : {true, false}) {
    SyntheticHandOptions o;
    o.right_hand = right;
    const auto h = drawSyntheticHand(o);
    const DetectionTrace t = traceOf(h);
    ASSERT_TRUE(t.tips_gaps.valid);
    EXPECT_EQ(t.tips_gaps.hand, right ? Handedness::Right : Handedness::Left);
    EXPECT_LT(cv::norm(t.tips_gaps.tips[0] - h.tip[0]) / h.fw, 0.45);  // the thumb is the thumb
    DetectorOptions palm_up;
    palm_up.hand_frame.palm_faces_camera = true;
    EXPECT_EQ(traceOf(h, palm_up).tips_gaps.hand, right ? Handedness::Left : Handedness::Right);
  }
}

TEST(TipsGaps, HandednessFromTheThumbsSide) {
  // Fingers pointing up (-y) from the centre: a right hand seen from the back has its thumb left.
  const cv::Point2f c(0.f, 0.f), up(0.f, -1.f);
  EXPECT_EQ(handednessFromThumb(c, up, {-50.f, 0.f}, false), Handedness::Right);
  EXPECT_EQ(handednessFromThumb(c, up, {50.f, 0.f}, false), Handedness::Left);
  EXPECT_EQ(handednessFromThumb(c, up, {-50.f, 0.f}, true), Handedness::Left);
  EXPECT_EQ(handednessFromThumb(c, up, {0.f, -50.f}, false), Handedness::Unknown);
}

TEST(TipsGaps, RotatedHandsKeepTheirFingers) {
  for (double angle : {90.0, 180.0, 270.0, -30.0}) {
    SyntheticHandOptions o;
    o.angle_deg = angle;
    o.centre = {200.f, 130.f};
    o.finger_width = 22.0;
    const auto h = drawSyntheticHand(o);
    const DetectionTrace t = traceOf(h);
    SCOPED_TRACE(angle);
    expectTipsNear(t.tips_gaps, h, 0.45);
    EXPECT_EQ(t.tips_gaps.hand, Handedness::Right);
  }
}

TEST(TipsGaps, AMissingFingerIsTooFewFingertips) {
  SyntheticHandOptions o;
  o.little_finger = false;
  const auto h = drawSyntheticHand(o);
  const DetectionTrace t = traceOf(h);
  EXPECT_FALSE(t.tips_gaps.valid);
  ASSERT_TRUE(t.tips_gaps.reason.has_value());
  EXPECT_EQ(*t.tips_gaps.reason, Reason::TooFewFingertips);
}

bool byContour(const TipCandidate& a, const TipCandidate& b) {
  return a.first < b.first;
}

// The five chosen caps of a detection as candidates of a half turn each, in contour order.
std::vector<TipCandidate> trueCaps(const TipsGaps& tg) {
  std::vector<TipCandidate> cands;
  for (int f = 0; f < kFingerCount; ++f) {
    const int k = tg.tip_at[f];
    cands.push_back({tg.contour[k], CV_PI, k, k, 0.0});
  }
  std::sort(cands.begin(), cands.end(), byContour);
  return cands;
}

TEST(TipsGaps, SelectionLeavesOutABumpAtTheThumbsWeb) {
  // The five true caps plus a bump on the thumb-index web: the hand model keeps the true five.
  const auto h = drawSyntheticHand();
  const DetectionTrace t = traceOf(h);
  const TipsGaps& tg = t.tips_gaps;
  ASSERT_TRUE(tg.valid);
  std::vector<TipCandidate> cands = trueCaps(tg);
  const int web = tg.gap_at[0];
  cands.push_back({tg.contour[web], 0.6 * CV_PI, web, web, 0.0});
  std::sort(cands.begin(), cands.end(), byContour);
  const std::array<int, 5> pick =
      selectFiveTips(tg.contour, cands, t.frame.palm_centre, t.frame.palm_radius, h.fw);
  for (int i : pick) EXPECT_NE(cands[i].first, web);
}

TEST(TipsGaps, ASecondCornerBeyondAnEndTipCostsNothing) {
  // A cap's second corner (0.7 FW down the little finger's outer side, nearer the palm) beyond the
  // chosen little fingertip is explained by it, as one between two chosen tips is: the choice and
  // its cost stay. When it cost as a missed fingertip, a spread hand whose little finger showed two
  // corners was better explained without its thumb, each finger taken for its neighbour (a white
  // table photo, Hand_0000230).
  const auto h = drawSyntheticHand();
  const DetectionTrace t = traceOf(h);
  const TipsGaps& tg = t.tips_gaps;
  ASSERT_TRUE(tg.valid);
  const std::vector<TipCandidate> cands = trueCaps(tg);
  const int step = tg.tip_at[4] > tg.tip_at[0] ? 1 : -1;  // along the contour past the little tip
  int corner = tg.tip_at[4];
  while (cv::norm(tg.contour[corner] - tg.tips[4]) < 0.7 * h.fw) corner += step;
  ASSERT_LE(cv::norm(tg.contour[corner] - t.frame.palm_centre),
            cv::norm(tg.tips[4] - t.frame.palm_centre));
  double cost_five = 0.0, cost_six = 0.0;
  const std::array<int, 5> five = selectFiveTips(tg.contour, cands, t.frame.palm_centre,
                                                 t.frame.palm_radius, h.fw, -1, &cost_five);
  std::vector<TipCandidate> six = cands;
  six.push_back({tg.contour[corner], 0.9 * CV_PI, corner, corner, 0.0});
  std::sort(six.begin(), six.end(), byContour);
  const std::array<int, 5> pick = selectFiveTips(tg.contour, six, t.frame.palm_centre,
                                                 t.frame.palm_radius, h.fw, -1, &cost_six);
  ASSERT_GE(five[0], 0);
  ASSERT_GE(pick[0], 0);
  for (int j = 0; j < 5; ++j) EXPECT_EQ(six[pick[j]].first, cands[five[j]].first) << j;
  EXPECT_NEAR(cost_six, cost_five, 1e-9);
}

TEST(TipsGaps, BayShapeTellsAUFromAV) {
  // A U-shaped bay (a lost nail between two horns) is as wide at half its depth as at its mouth;
  // a V-shaped notch (two touching fingertips) is half as wide there.
  std::vector<cv::Point2f> u, v;
  for (int i = 0; i <= 20; ++i) u.emplace_back(0.f, static_cast<float>(i));              // down
  for (int i = 1; i <= 20; ++i) u.emplace_back(static_cast<float>(i), 20.f);             // across
  for (int i = 19; i >= 0; --i) u.emplace_back(20.f, static_cast<float>(i));             // up
  for (int i = 0; i <= 20; ++i) v.emplace_back(0.5f * i, static_cast<float>(i));         // down-in
  for (int i = 19; i >= 0; --i) v.emplace_back(20.f - 0.5f * i, static_cast<float>(i));  // up-out
  const BayShape bu = bayShape(u, 0, static_cast<int>(u.size()) - 1);
  const BayShape bv = bayShape(v, 0, static_cast<int>(v.size()) - 1);
  EXPECT_NEAR(bu.depth, 20.f, 0.01f);
  EXPECT_NEAR(bu.width_at_half, 20.f, 0.01f);
  EXPECT_NEAR(bv.depth, 20.f, 0.01f);
  EXPECT_NEAR(bv.width_at_half, 10.f, 1.01f);
}

TEST(TipsGaps, OnlyABayNoDeeperThanANailJoinsTwoCornersIntoOneTip) {
  // Two horns 0.8 FW apart (FW 20 px) with a bay between them: 0.6 FW deep, a lost nail, they may
  // be one fingertip; 3 FW deep, the slit between two fingertips spread a little apart, as wide at
  // half its depth, they are two.
  const double fw = 20.0;
  auto bay = [](float depth) {
    std::vector<cv::Point2f> c;
    for (int i = 0; i <= 40; ++i) c.emplace_back(0.f, depth * static_cast<float>(i) / 40.f);
    for (int i = 1; i < 16; ++i) c.emplace_back(static_cast<float>(i), depth);
    for (int i = 40; i >= 0; --i) c.emplace_back(16.f, depth * static_cast<float>(i) / 40.f);
    return c;
  };
  const std::vector<cv::Point2f> nail = bay(static_cast<float>(0.6 * fw));
  const std::vector<cv::Point2f> slit = bay(static_cast<float>(3.0 * fw));
  const auto joined = nailBayPairCost(nail, 0, static_cast<int>(nail.size()) - 1, fw);
  ASSERT_TRUE(joined.has_value());
  EXPECT_NEAR(*joined, 0.25 * 2.0 * (0.8 - 0.6) / 0.5, 1e-6);  // wide at half its depth: a quarter
  EXPECT_FALSE(nailBayPairCost(slit, 0, static_cast<int>(slit.size()) - 1, fw).has_value());
  EXPECT_FALSE(nailBayPairCost(nail, 0, static_cast<int>(nail.size()) - 1, 0.7 * fw).has_value())
      << "1.14 finger widths apart";
}

}  // namespace
}  // namespace fj::core
