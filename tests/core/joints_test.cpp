// Stage 4: finger bands, tips on the axis, webs, and the joints along constructed fingers.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <string>
#include <utility>
#include <vector>

#include "detector/detector.h"
#include "detector/finger_band.h"
#include "detector/geometry_util.h"
#include "detector/joints.h"
#include "synthetic_hand.h"

namespace fj::core {
namespace {

using test::drawCapsule;
using test::drawSyntheticHand;
using test::SyntheticHandOptions;

// One straight finger (a capsule) from a palm blob, on a light table, as the joint stage sees it.
struct FingerScene {
  cv::Mat grey, mask;
  cv::Point2f tip, dir;  // dir: unit, tip towards the palm
  float width = 0.f;
  std::vector<cv::Point2f> contour;
};

FingerScene straightFinger(double angle_deg, float width, bool neighbours) {
  FingerScene s;
  s.width = width;
  const double a = angle_deg * CV_PI / 180.0;
  s.dir = {static_cast<float>(-std::sin(a)), static_cast<float>(-std::cos(a))};  // towards palm
  const cv::Point2f q = perp(s.dir);
  const cv::Point2f base(200.f, 70.f);
  s.tip = base - 150.f * s.dir;
  cv::Mat img(300, 400, CV_8UC3, cv::Scalar(226, 229, 232));
  const cv::Scalar skin(118, 148, 198);
  cv::circle(img, base, 60, skin, cv::FILLED);
  drawCapsule(img, base, s.tip + 0.5f * width * s.dir, width, skin);
  if (neighbours) {
    // Two touching neighbours, a little shorter, with a dark crease along each shared edge.
    for (float side : {-1.f, 1.f}) {
      const cv::Point2f off = side * width * q;
      drawCapsule(img, base + off, s.tip + off + (0.5f * width + 25.f) * s.dir, width, skin);
      cv::line(img, base + 0.5f * off, s.tip + 0.5f * off + 30.f * s.dir, skin * 0.68, 1);
    }
  }
  cv::Mat g8;
  cv::cvtColor(img, g8, cv::COLOR_BGR2GRAY);
  g8.convertTo(s.grey, CV_32F);
  cv::GaussianBlur(s.grey, s.grey, cv::Size(0, 0), 0.8);
  cv::compare(g8, 200, s.mask, cv::CMP_LT);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(s.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  for (const auto& p : contours.front()) s.contour.emplace_back(p);
  return s;
}

double angleDeg(cv::Point2f a, cv::Point2f b) {
  return std::acos(std::clamp(dot(normalized(a), normalized(b)), -1.f, 1.f)) * 180.0 / CV_PI;
}

TEST(FingerBand, InMaskTakesThePixelStdLroundNames) {
  // One pixel set per row and column of a small mask: inMask must name the same pixel as
  // std::lround on both coordinates, halves and the largest float below a half included.
  cv::Mat mask = cv::Mat::zeros(5, 7, CV_8U);
  const float below_half = std::nextafter(0.5f, 0.f);
  const std::vector<float> vs = {-0.5f, -below_half, -0.1f, 0.f,  below_half, 0.5f, 1.49f,
                                 2.5f,  3.5f,        5.5f,  6.4f, 6.5f,       7.f,  NAN};
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) {
      mask.setTo(0);
      mask.at<unsigned char>(y, x) = 255;
      for (float px : vs)
        for (float py : vs) {
          const bool expected =
              !std::isnan(px) && !std::isnan(py) && std::lround(px) == x && std::lround(py) == y;
          EXPECT_EQ(inMask(mask, {px, py}), expected) << px << ", " << py;
        }
    }
}

TEST(FingerBand, StraightFingerGivesItsAxisAndWidth) {
  const FingerScene s = straightFinger(20.0, 28.f, false);
  // Start 12 degrees off and a few px off-centre.
  const float r = static_cast<float>(12.0 * CV_PI / 180.0);
  const cv::Point2f d0(std::cos(r) * s.dir.x - std::sin(r) * s.dir.y,
                       std::sin(r) * s.dir.x + std::cos(r) * s.dir.y);
  const FingerBand b =
      traceFingerBand(s.grey, s.mask, s.tip + 5.f * perp(s.dir), d0, s.width, 120.f);
  ASSERT_TRUE(b.valid);
  EXPECT_LT(angleDeg(b.dir, s.dir), 2.0);
  EXPECT_NEAR(b.widthAt(2.0f * s.width), s.width, 0.08f * s.width);
  EXPECT_NEAR(b.medianWidth(s.width, 3.f * s.width), s.width, 0.08f * s.width);
  EXPECT_LT(std::abs(cross(s.dir, b.tip - s.tip)), 1.5f);  // the axis runs through the tip
  EXPECT_TRUE(b.left_free[b.s.size() / 2] && b.right_free[b.s.size() / 2]);
}

TEST(FingerBand, TouchingNeighboursAreSeparatedByTheirCreases) {
  const FingerScene s = straightFinger(-10.0, 26.f, true);
  const FingerBand b = traceFingerBand(s.grey, s.mask, s.tip, s.dir, s.width, 120.f);
  ASSERT_TRUE(b.valid);
  EXPECT_LT(angleDeg(b.dir, s.dir), 2.0);
  // Beyond the neighbours' tips the boundaries are the creases, one finger width apart.
  EXPECT_NEAR(b.widthAt(2.5f * s.width), s.width, 0.12f * s.width);
  const std::size_t i = b.s.size() * 3 / 4;
  EXPECT_FALSE(b.left_free[i]);
  EXPECT_FALSE(b.right_free[i]);
}

TEST(FingerBand, DistalEndWhereTheAxisCrossesTheOutline) {
  const FingerScene s = straightFinger(30.0, 28.f, false);
  int near = 0;
  for (std::size_t k = 0; k < s.contour.size(); ++k)
    if (cv::norm(s.contour[k] - s.tip) < cv::norm(s.contour[near] - s.tip))
      near = static_cast<int>(k);
  const cv::Point2f end =
      distalEndOnAxis(s.contour, near, 25, s.tip + 40.f * s.dir, s.dir, 0.35f * s.width);
  EXPECT_LT(cv::norm(end - s.tip), 1.5);
}

TEST(FingerBand, WebFollowsTheCreaseBetweenTouchingFingers) {
  const FingerScene s = straightFinger(0.0, 26.f, true);
  // The crease on the +q side runs from the neighbour's tip towards the palm blob.
  const cv::Point2f q = perp(s.dir);
  const cv::Point2f start = s.tip + 0.5f * s.width * q + 32.f * s.dir;
  const auto path = traceWeb(s.grey, start, s.dir, s.width, 150.f);
  ASSERT_GT(path.size(), 40u);
  for (const auto& p : path) EXPECT_LT(std::abs(cross(s.dir, p - start)), 2.5f);
}

TEST(Joints, ProportionsAlongStraightFingersWithoutCreases) {
  SyntheticHandOptions o;
  o.creases = false;
  const auto h = drawSyntheticHand(o);
  Detector det;
  const DetectionResult r = det.detect(h.image);
  ASSERT_TRUE(r.hasJoints());
  for (int f = 0; f < kFingerCount; ++f) {
    EXPECT_LT(cv::norm(r.fingers[f].pip.pos - h.pip[f]) / h.fw, 0.4) << "finger " << f;
    EXPECT_LT(cv::norm(r.fingers[f].mcp.pos - h.mcp[f]) / h.fw, 0.5) << "finger " << f;
  }
  // The DIP lies between tip and PIP on the axis.
  for (int f = 1; f < kFingerCount; ++f) {
    const FingerResult& fr = r.fingers[f];
    ASSERT_TRUE(fr.dip.valid);
    const float t = dot(fr.dip.pos - fr.tip.pos, normalized(fr.pip.pos - fr.tip.pos)) /
                    static_cast<float>(cv::norm(fr.pip.pos - fr.tip.pos));
    EXPECT_GT(t, 0.3f);
    EXPECT_LT(t, 0.6f);
  }
  EXPECT_FALSE(r.fingers[0].dip.valid);  // the thumb has none
  EXPECT_NEAR(r.finger_width_px, h.fw, 0.12 * h.fw);
}

TEST(Joints, PipMovesOntoADrawnCrease) {
  // The middle finger's knuckle creases drawn 0.4 FW further from its tip than its proportions
  // say: the PIP follows the creases; with the crease search off it stays at the proportion.
  SyntheticHandOptions o;
  o.crease_offset_fw = 0.4;
  const auto h = drawSyntheticHand(o);
  Detector det;
  const DetectionResult r = det.detect(h.image);
  ASSERT_TRUE(r.hasJoints());
  EXPECT_LT(cv::norm(r.fingers[2].pip.pos - h.pip[2]) / h.fw, 0.15);
  DetectorOptions off;
  off.joints.crease_search_fw = 0.0;
  const DetectionResult r0 = Detector(off).detect(h.image);
  ASSERT_TRUE(r0.hasJoints());
  EXPECT_GT(cv::norm(r0.fingers[2].pip.pos - h.pip[2]) / h.fw, 0.25);
}

TEST(Joints, ThumbJointsLieOnItsCentreLine) {
  const auto h = drawSyntheticHand();
  Detector det;
  const DetectionResult r = det.detect(h.image);
  ASSERT_TRUE(r.hasJoints());
  const FingerResult& t = r.fingers[0];
  EXPECT_LT(cv::norm(t.tip.pos - h.tip[0]) / h.fw, 0.3);
  EXPECT_LT(cv::norm(t.pip.pos - h.pip[0]) / h.fw, 0.35);
  EXPECT_LT(cv::norm(t.mcp.pos - h.mcp[0]) / h.fw, 0.5);
  ASSERT_EQ(t.centre_line.size(), 3u);
  EXPECT_GT(t.width_px, 0.9 * h.fw);
}

TEST(Joints, AdductedThumbKeepsItsMcpOnTheThumb) {
  // The thumb lies along the index, touching it: the notch between them is at the thumb's cap,
  // not at its web. The thumb's joints must stay on the thumb, its MCP on the radial side of the
  // index's, the two fingers not crossing; for both hands.
  for (bool right : {true, false}) {
    SyntheticHandOptions o;
    o.thumb_adducted = true;
    o.fingers_touch = true;  // the long fingers closed too, as on those photos
    o.right_hand = right;
    const auto h = drawSyntheticHand(o);
    const DetectionResult r = Detector().detect(h.image);
    ASSERT_TRUE(r.hasJoints()) << (right ? "right" : "left");
    const FingerResult& t = r.fingers[0];
    const FingerResult& i = r.fingers[1];
    EXPECT_LT(cv::norm(t.pip.pos - h.pip[0]) / h.fw, 0.5) << (right ? "right" : "left");
    EXPECT_LT(cv::norm(t.mcp.pos - h.mcp[0]) / h.fw, 0.6) << (right ? "right" : "left");
    // Radial side: the thumb's MCP on the same side of the index's axis as the thumb's tip.
    const cv::Point2f ia = i.tip.pos - i.mcp.pos;
    EXPECT_GT(cross(ia, t.mcp.pos - i.mcp.pos) * cross(ia, t.tip.pos - i.mcp.pos), 0.f)
        << (right ? "right" : "left");
    EXPECT_TRUE(r.reasons.empty()) << (right ? "right" : "left") << ": " << r.reasons.size();
  }
}

// Spread fingers without knuckle creases, on either table, each long finger marked by `mark(h, f)`;
// the PIPs' errors, FW, named by table and finger (a hand without joints fails the test).
std::vector<std::pair<std::string, double>> pipErrorsWithMarks(
    const std::function<void(test::SyntheticHand&, int)>& mark) {
  std::vector<std::pair<std::string, double>> errors;
  for (bool dark : {false, true}) {
    SyntheticHandOptions o;
    o.creases = false;
    o.dark_table = dark;
    auto h = drawSyntheticHand(o);
    for (int f = 1; f < kFingerCount; ++f) mark(h, f);
    Detector det;
    if (dark) det.setBackground(h.background);
    const DetectionResult r = det.detect(h.image);
    EXPECT_TRUE(r.hasJoints()) << (dark ? "dark" : "light");
    if (!r.hasJoints()) continue;
    for (int f = 1; f < kFingerCount; ++f)
      errors.emplace_back(std::string(dark ? "dark" : "light") + " finger " + std::to_string(f),
                          cv::norm(r.fingers[f].pip.pos - h.pip[f]) / h.fw);
  }
  return errors;
}

// Each long finger crossed by one dark line at `fraction` of the way from its tip to its webs'
// level (fraction < 0: at its DIP, by the anatomical DIP ratio).
std::vector<std::pair<std::string, double>> pipErrorsWithALineAcross(double fraction) {
  const DetectorOptions defaults;
  return pipErrorsWithMarks([&](test::SyntheticHand& h, int f) {
    const cv::Point2f d = normalized(h.mcp[f] - h.tip[f]), q = perp(d);
    const cv::Point2f web = f == 1   ? h.gap[1]
                            : f == 4 ? h.gap[3]
                                     : 0.5f * (h.gap[f - 1] + h.gap[f]);
    const float dip = static_cast<float>(defaults.joints.dip_of_pip[f - 1]);
    const cv::Point2f c =
        fraction < 0.0 ? h.tip[f] + dip * (h.pip[f] - h.tip[f])
                       : h.tip[f] + static_cast<float>(fraction) * dot(web - h.tip[f], d) * d;
    const float half = 0.45f * static_cast<float>(h.fw);
    const cv::Vec3b skin = h.image.at<cv::Vec3b>(cv::Point(c));
    cv::line(h.image, c - half * q, c + half * q,
             cv::Scalar(0.6 * skin[0], 0.6 * skin[1], 0.6 * skin[2]), 2, cv::LINE_AA);
  });
}

TEST(Joints, PipIsNotDrawnOntoTheDarkLineOfTheWeb) {
  // A line at the webs' level: the shadow of a web, often the strongest line along a finger.
  for (const auto& [finger, e] : pipErrorsWithALineAcross(1.0)) EXPECT_LT(e, 0.4) << finger;
}

TEST(Joints, PipIsNotDrawnOntoADeepDipCrease) {
  // A deep crease across each DIP alone (the PIP's own creases too faint to see).
  for (const auto& [finger, e] : pipErrorsWithALineAcross(-1.0)) EXPECT_LT(e, 0.4) << finger;
}

TEST(Joints, PipIsNotDrawnToTheEdgeOfABrightNail) {
  // Each long finger with a bright nail, its proximal edge a step from bright to skin 0.8 FW from
  // the tip. A step is no crease: it is darker than one side only. On the generated hands such an
  // edge drew the DIP, and the PIP with it, towards the tip.
  const auto errors = pipErrorsWithMarks([](test::SyntheticHand& h, int f) {
    const cv::Point2f d = normalized(h.pip[f] - h.tip[f]), q = perp(d);
    const float fw = static_cast<float>(h.fw);
    const cv::Point2f a = h.tip[f] + 0.2f * fw * d, b = h.tip[f] + 0.8f * fw * d;
    const std::vector<cv::Point> nail = {cv::Point(a - 0.3f * fw * q), cv::Point(a + 0.3f * fw * q),
                                         cv::Point(b + 0.3f * fw * q),
                                         cv::Point(b - 0.3f * fw * q)};
    const cv::Vec3b skin = h.image.at<cv::Vec3b>(cv::Point(b + 0.5f * fw * d));
    cv::fillConvexPoly(h.image, nail,
                       cv::Scalar(std::min(255, skin[0] * 3 / 2), std::min(255, skin[1] * 3 / 2),
                                  std::min(255, skin[2] * 3 / 2)),
                       cv::LINE_AA);
  });
  ASSERT_EQ(errors.size(), 8u);
  for (const auto& [finger, e] : errors) EXPECT_LT(e, 0.25) << finger;
}

TEST(Joints, FingerWidthFromTheBandsAcrossThePips) {
  // The middle finger's band width, where it is plausible against the current estimate.
  EXPECT_FLOAT_EQ(handFingerWidth({0.f, 19.f, 20.f, 18.5f, 16.f}, 21.f), 20.f);
  // A middle band over two fingers (pressed against the ring finger without a visible crease):
  // the neighbours' widths, scaled to the middle finger (0.96, 0.93, 0.82), give the width.
  EXPECT_NEAR(handFingerWidth({0.f, 19.f, 37.f, 18.5f, 16.f}, 24.f), 19.f / 0.96f, 1e-4f);
  // Its neighbours merged instead: the middle finger stands.
  EXPECT_FLOAT_EQ(handFingerWidth({0.f, 38.f, 20.f, 37.f, 16.f}, 21.f), 20.f);
  // No middle band: the others' median; nothing plausible: the estimate stays.
  EXPECT_NEAR(handFingerWidth({0.f, 19.2f, 0.f, 18.6f, 16.4f}, 21.f), 20.f, 0.01f);
  EXPECT_FLOAT_EQ(handFingerWidth({0.f, 0.f, 0.f, 0.f, 0.f}, 21.f), 21.f);
}

TEST(Joints, WebTraceLengthZeroKeepsTheNotch) {
  // Touching long fingers: the webs are followed along their creases beyond the outline's notch;
  // with joints.web_trace_fw = 0 each web is the notch itself.
  SyntheticHandOptions o;
  o.fingers_touch = true;
  const auto h = drawSyntheticHand(o);
  const DetectionResult traced = Detector().detect(h.image);
  ASSERT_TRUE(traced.hasJoints());
  DetectorOptions opt;
  opt.joints.web_trace_fw = 0.0;
  const DetectionResult notch = Detector(opt).detect(h.image);
  ASSERT_TRUE(notch.hasJoints());
  std::size_t longest = 0;
  for (int g = 1; g < kGapCount; ++g) {
    ASSERT_EQ(notch.gap_splits[g].size(), 1u) << g;
    EXPECT_EQ(notch.gaps[g].pos, notch.gap_splits[g].front()) << g;
    // Both start from the same notch; the traced web lies beyond it, towards the wrist.
    ASSERT_FALSE(traced.gap_splits[g].empty());
    EXPECT_LT(cv::norm(traced.gap_splits[g].front() - notch.gaps[g].pos), 1e-3) << g;
    longest = std::max(longest, traced.gap_splits[g].size());
  }
  EXPECT_GT(longest, 3u);  // some web was followed along its crease
}

}  // namespace
}  // namespace fj::core
