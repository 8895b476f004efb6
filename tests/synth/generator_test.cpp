#include "synth/generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <opencv2/imgproc.hpp>

#include "detector/errors.h"
#include "synth/scene.h"
#include "test_util.h"

namespace fj::core {
namespace {

using test::identical;
using test::unit;

SynthOptions options(std::uint64_t seed, cv::Size size = {640, 480}) {
  SynthOptions o;
  o.seed = seed;
  o.image_size = size;
  return o;
}

double medianOf(std::vector<double> x) {
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

bool isFingerPart(std::uint8_t p, int finger) {
  return part::fingerOf(p) == finger;
}

std::uint8_t partAt(const SynthFrame& f, const Eigen::Vector2d& px) {
  const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
  if (u < 0 || v < 0 || u >= f.part.cols || v >= f.part.rows) return part::kNone;
  return f.part.at<std::uint8_t>(v, u);
}

TEST(SynthGenerator, SameSeedGivesTheSamePixels) {
  const SynthGenerator a(options(7)), b(options(7));
  const SynthFrame a0 = a.frame(0), b0 = b.frame(0);
  EXPECT_TRUE(identical(a0.image, b0.image));
  EXPECT_TRUE(identical(a0.background, b0.background));
  for (int k = 0; k < kHandKeypointCount; ++k)
    EXPECT_EQ(a0.truth.view.keypoints[k].px, b0.truth.view.keypoints[k].px);
  // The order of the calls does not matter.
  const SynthFrame a2 = a.frame(2);
  const SynthFrame a1 = a.frame(1), b1 = b.frame(1);
  EXPECT_TRUE(identical(a1.image, b1.image));
  EXPECT_FALSE(identical(a1.image, a2.image));
  // Another seed, another frame.
  const SynthGenerator c(options(8));
  EXPECT_FALSE(identical(c.frame(0).image, a0.image));
  EXPECT_EQ(a0.image.type(), CV_8UC3);
  EXPECT_EQ(a0.image.size(), cv::Size(640, 480));
}

TEST(SynthGenerator, TwoDTruthIsTheProjectionOfTheThreeDTruth) {
  const SynthGenerator gen(options(11));
  for (int i = 0; i < 4; ++i) {
    const SynthFrame f = gen.frame(i);
    for (const SynthKeypoint& k : f.truth.view.keypoints) {
      const auto px = gen.camera().project(k.table_mm);
      ASSERT_TRUE(px);
      EXPECT_LT((*px - k.px).norm(), 1e-9);
      EXPECT_EQ(k.visibility > 0, gen.camera().contains(k.px));
    }
    for (const SynthGap& g : f.truth.view.gaps) {
      EXPECT_DOUBLE_EQ(g.table_mm.z(), 0.0);
      if (g.visibility == 2) {
        EXPECT_LT((*gen.camera().project(g.table_mm) - g.px).norm(), 1e-6);
      }
    }
  }
}

// The middle finger's width across its PIP in the rendered part buffer, px.
double renderedWidth(const SynthFrame& f) {
  const auto& kp = f.truth.view.keypoints;
  const int m = idx(Finger::Middle);
  const Eigen::Vector2d pip = kp[keypointIndex(Finger::Middle, JointKind::Pip)].px;
  const Eigen::Vector2d d = unit(unit(pip - kp[keypointIndex(Finger::Middle, JointKind::Mcp)].px) +
                                 unit(kp[keypointIndex(Finger::Middle, JointKind::Dip)].px - pip));
  const Eigen::Vector2d n(-d.y(), d.x());
  double width = 0.0;
  for (double sign : {-1.0, 1.0}) {
    double s = 0.0;
    while (s < 200.0) {
      const Eigen::Vector2d q = pip + n * (sign * (s + 0.1));
      const int u = static_cast<int>(std::lround(q.x())), v = static_cast<int>(std::lround(q.y()));
      if (u < 0 || v < 0 || u >= f.part.cols || v >= f.part.rows) break;
      if (!isFingerPart(f.part.at<std::uint8_t>(v, u), m)) break;
      s += 0.1;
    }
    width += s;
  }
  return width;
}

TEST(SynthGenerator, TruthMatchesTheRenderedHand) {
  const SynthGenerator gen(options(21, {1024, 768}));
  std::vector<double> mcp_depth_fw;
  int inside = 0;
  const int n = 14;
  for (int i = 0; i < n; ++i) {
    const SynthFrame f = gen.frame(i);
    const SynthView& v = f.truth.view;
    SCOPED_TRACE("frame " + std::to_string(i));
    inside += v.fully_inside;
    // Finger width ~45-55 px at 1024x768 (15-19 mm fingers).
    EXPECT_GT(v.finger_width_px, 40.0);
    EXPECT_LT(v.finger_width_px, 62.0);
    EXPECT_NEAR(renderedWidth(f), v.finger_width_px, 3.0);
    for (Finger finger : kAllFingers) {
      const int fi = idx(finger);
      const auto& tip = v.keypoints[keypointIndex(finger, JointKind::Tip)];
      const auto& prev = v.keypoints[keypointIndex(
          finger, finger == Finger::Thumb ? JointKind::Pip : JointKind::Dip)];
      if (tip.visibility == 0 || prev.visibility == 0) continue;
      // The tip is the distal end of the finger: on its outline, the finger just behind it.
      const Eigen::Vector2d back = tip.px - unit(tip.px - prev.px) * 3.0;
      EXPECT_TRUE(isFingerPart(partAt(f, back), fi)) << "finger " << fi;
      const Eigen::Vector2d beyond = tip.px + unit(tip.px - prev.px) * 3.0;
      EXPECT_FALSE(part::isHand(partAt(f, beyond))) << "finger " << fi;
      // Joints lie on their own finger (the MCP also on the back of the hand).
      for (JointKind k : {JointKind::Pip, JointKind::Dip, JointKind::Mcp}) {
        if (finger == Finger::Thumb && k == JointKind::Dip) continue;
        const auto& j = v.keypoints[keypointIndex(finger, k)];
        if (j.visibility != 2) continue;
        const std::uint8_t p = partAt(f, j.px);
        if (k == JointKind::Mcp) {
          EXPECT_TRUE(isFingerPart(p, fi) || p == part::kPalm || p == part::kWeb) << fi;
        } else {
          EXPECT_TRUE(isFingerPart(p, fi)) << "finger " << fi << " joint " << static_cast<int>(k);
        }
      }
    }
    // Gaps seen on the table lie on the table, between their two fingers.
    for (int g = 0; g < kGapCount; ++g) {
      const SynthGap& gap = v.gaps[g];
      if (gap.visibility != 2) continue;
      const int gu = static_cast<int>(std::floor(gap.px.x())),
                gv = static_cast<int>(std::floor(gap.px.y()));
      const float tx = static_cast<float>(gap.px.x() - gu),
                  ty = static_cast<float>(gap.px.y() - gv);
      const cv::Mat& A = f.alpha;
      const float alpha =
          (A.at<float>(gv, gu) * (1 - tx) + A.at<float>(gv, gu + 1) * tx) * (1 - ty) +
          (A.at<float>(gv + 1, gu) * (1 - tx) + A.at<float>(gv + 1, gu + 1) * tx) * ty;
      EXPECT_LT(alpha, 0.6f) << "gap " << g;
    }
    // The MCP lies proximal of the level of its neighbouring gaps (middle and ring fingers).
    for (Finger finger : {Finger::Middle, Finger::Ring}) {
      const int fi = idx(finger);
      const SynthGap& a = v.gaps[fi - 1];
      const SynthGap& b = v.gaps[fi];
      if (a.visibility == 0 || b.visibility == 0) continue;
      const Eigen::Vector2d mcp = v.keypoints[keypointIndex(finger, JointKind::Mcp)].px;
      const Eigen::Vector2d pip = v.keypoints[keypointIndex(finger, JointKind::Pip)].px;
      const Eigen::Vector2d dir = unit(pip - mcp);
      // Signed distance from the MCP to the gap line, along the finger, towards the wrist.
      const Eigen::Vector2d line = unit(b.px - a.px);
      Eigen::Vector2d normal(-line.y(), line.x());
      if (normal.dot(dir) < 0) normal = -normal;
      const double depth = (a.px - mcp).dot(normal) / v.finger_width_px;
      EXPECT_GT(depth, 0.15) << "finger " << fi;
      EXPECT_LT(depth, 1.8) << "finger " << fi;
      mcp_depth_fw.push_back(depth);
    }
  }
  EXPECT_GE(inside, n - 2);
  ASSERT_FALSE(mcp_depth_fw.empty());
  std::nth_element(mcp_depth_fw.begin(), mcp_depth_fw.begin() + mcp_depth_fw.size() / 2,
                   mcp_depth_fw.end());
  const double median = mcp_depth_fw[mcp_depth_fw.size() / 2];
  RecordProperty("mcp_gap_depth_median_fw", std::to_string(median));
  EXPECT_GT(median, 0.6);
  EXPECT_LT(median, 1.25);
}

// The joints lie where the person-made labels of ../shared/data/11k_dorsal put them on real hands
// seen from above: the medians over its 46 labelled images (tip->PIP and PIP->MCP per finger, the
// thumb's tip->IP and tip->MCP, in finger widths; the label medians' standard error is about
// 0.03 FW). Bone lengths alone give a proximal phalanx 0.15-0.2 FW and a thumb 0.7 FW longer.
TEST(SynthGenerator, JointsHaveTheProportionsOfTheLabelledHands) {
  const SynthGenerator gen(options(5));
  struct Span {
    Finger finger;
    JointKind from, to;
    double label_median_fw;
  };
  const std::array<Span, 10> spans = {{{Finger::Thumb, JointKind::Tip, JointKind::Pip, 1.38},
                                       {Finger::Thumb, JointKind::Tip, JointKind::Mcp, 2.70},
                                       {Finger::Index, JointKind::Tip, JointKind::Pip, 2.40},
                                       {Finger::Index, JointKind::Pip, JointKind::Mcp, 2.21},
                                       {Finger::Middle, JointKind::Tip, JointKind::Pip, 2.75},
                                       {Finger::Middle, JointKind::Pip, JointKind::Mcp, 2.51},
                                       {Finger::Ring, JointKind::Tip, JointKind::Pip, 2.61},
                                       {Finger::Ring, JointKind::Pip, JointKind::Mcp, 2.32},
                                       {Finger::Little, JointKind::Tip, JointKind::Pip, 2.06},
                                       {Finger::Little, JointKind::Pip, JointKind::Mcp, 1.74}}};
  std::array<std::vector<double>, spans.size()> fw;
  for (int i = 0; i < 24; ++i) {
    const SynthView& v = gen.frame(i).truth.view;
    for (std::size_t k = 0; k < spans.size(); ++k) {
      const auto& a = v.keypoints[keypointIndex(spans[k].finger, spans[k].from)];
      const auto& b = v.keypoints[keypointIndex(spans[k].finger, spans[k].to)];
      if (a.visibility == 0 || b.visibility == 0) continue;
      fw[k].push_back((a.px - b.px).norm() / v.finger_width_px);
    }
  }
  for (std::size_t k = 0; k < spans.size(); ++k) {
    SCOPED_TRACE("span " + std::to_string(k));
    ASSERT_GE(fw[k].size(), 20u);
    std::nth_element(fw[k].begin(), fw[k].begin() + fw[k].size() / 2, fw[k].end());
    EXPECT_NEAR(fw[k][fw[k].size() / 2], spans[k].label_median_fw, 0.1);
  }
}

// The thumb lies where the labelled thumbs of ../shared/data/11k_dorsal lie relative to the long
// fingers' knuckles: measured from the line through the index and little MCPs, the thumb's MCP is
// a median 1.52 FW below it (towards the wrist) and 0.77 FW out beyond the index MCP along it. The
// earlier generator put it at 2.44 and 1.74 FW, about 1 FW further out and lower.
TEST(SynthGenerator, ThumbLiesWhereTheLabelledThumbsLie) {
  const SynthGenerator gen(options(5));
  std::vector<double> below, out;
  for (int i = 0; i < 24; ++i) {
    const SynthView& v = gen.frame(i).truth.view;
    auto px = [&](Finger f, JointKind k) { return v.keypoints[keypointIndex(f, k)]; };
    const auto im = px(Finger::Index, JointKind::Mcp), lm = px(Finger::Little, JointKind::Mcp),
               mt = px(Finger::Middle, JointKind::Tip), mm = px(Finger::Middle, JointKind::Mcp),
               tm = px(Finger::Thumb, JointKind::Mcp);
    if (im.visibility == 0 || lm.visibility == 0 || mt.visibility == 0 || mm.visibility == 0 ||
        tm.visibility == 0)
      continue;
    const Eigen::Vector2d along = (lm.px - im.px).normalized();
    Eigen::Vector2d up(-along.y(), along.x());
    if (up.dot(mt.px - mm.px) < 0.0) up = -up;
    below.push_back(-up.dot(tm.px - im.px) / v.finger_width_px);
    out.push_back(-along.dot(tm.px - im.px) / v.finger_width_px);
  }
  ASSERT_GE(below.size(), 20u);
  EXPECT_NEAR(medianOf(below), 1.52, 0.25);
  EXPECT_NEAR(medianOf(out), 0.77, 0.25);
}

TEST(SynthGenerator, BothTableColours) {
  for (TableChoice choice : {TableChoice::Dark, TableChoice::Light}) {
    SynthOptions o = options(31);
    o.table = choice;
    const SynthGenerator gen(o);
    for (int i = 0; i < 2; ++i) {
      const SynthFrame f = gen.frame(i);
      cv::Mat grey;
      cv::cvtColor(f.background, grey, cv::COLOR_BGR2GRAY);
      const double mean = cv::mean(grey)[0];
      if (choice == TableChoice::Dark) {
        EXPECT_EQ(f.truth.table, TableKind::Dark);
        EXPECT_GT(mean, 12.0);
        EXPECT_LT(mean, 70.0);
      } else {
        EXPECT_EQ(f.truth.table, TableKind::Light);
        EXPECT_GT(mean, 170.0);
        EXPECT_LT(mean, 250.0);
      }
    }
  }
  // Mixed gives both.
  const SynthGenerator mixed(options(32));
  int dark = 0;
  for (int i = 0; i < 10; ++i) dark += mixed.frame(i).truth.table == TableKind::Dark;
  EXPECT_GT(dark, 0);
  EXPECT_LT(dark, 10);
}

TEST(SynthGenerator, BackgroundEqualsTheFrameOutsideTheHandUpToNoise) {
  SynthOptions o = options(41);
  for (double sigma : {2.0, 0.0}) {
    o.noise_sigma = sigma;
    const SynthGenerator gen(o);
    const SynthFrame f = gen.frame(0);
    // Away from the hand and its shadow (3 px for the optics' blur).
    cv::Mat touched = (f.alpha > 0.0f) | (f.shadow < 0.999f);
    cv::dilate(touched, touched, cv::Mat::ones(7, 7, CV_8U));
    const cv::Mat outside = touched == 0;
    ASSERT_GT(cv::countNonZero(outside), 640 * 480 / 3);
    cv::Mat diff;
    cv::subtract(f.image, f.background, diff, cv::noArray(), CV_32FC3);
    cv::Scalar mean, sd;
    cv::meanStdDev(diff, mean, sd, outside);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(mean[c], 0.0, 0.25);
      // Independent noise in both frames: sqrt(2) sigma (rounding adds ~0.4).
      EXPECT_NEAR(sd[c], std::sqrt(2.0) * sigma, sigma > 0 ? 0.6 : 0.5);
    }
    // The hand itself differs clearly.
    const cv::Mat hand = f.alpha > 0.99f;
    cv::Mat absdiff;
    cv::absdiff(f.image, f.background, absdiff);
    EXPECT_GT(cv::mean(absdiff, hand)[0] + cv::mean(absdiff, hand)[1] + cv::mean(absdiff, hand)[2],
              30.0);
  }
}

TEST(SynthGenerator, MotionBlurChangesOnlyTheBlur) {
  SynthOptions o = options(51);
  const SynthGenerator sharp(o);
  o.motion_blur_probability = 1.0;
  const SynthGenerator blurred(o);
  const SynthFrame a = sharp.frame(3), b = blurred.frame(3);
  EXPECT_FALSE(a.truth.motion_blur);
  EXPECT_TRUE(b.truth.motion_blur);
  EXPECT_GE(b.truth.motion_blur_px, 3.0);
  EXPECT_TRUE(identical(a.background, b.background));
  EXPECT_FALSE(identical(a.image, b.image));
  for (int k = 0; k < kHandKeypointCount; ++k)
    EXPECT_EQ(a.truth.view.keypoints[k].px, b.truth.view.keypoints[k].px);
  // The blur softens the hand's edges.
  cv::Mat ga, gb, la, lb;
  cv::cvtColor(a.image, ga, cv::COLOR_BGR2GRAY);
  cv::cvtColor(b.image, gb, cv::COLOR_BGR2GRAY);
  cv::Laplacian(ga, la, CV_32F);
  cv::Laplacian(gb, lb, CV_32F);
  const cv::Mat edge = (a.alpha > 0.05f) & (a.alpha < 0.95f);
  cv::Mat edges;
  cv::dilate(edge, edges, cv::Mat::ones(5, 5, CV_8U));
  EXPECT_LT(cv::norm(lb, cv::NORM_L2, edges), 0.8 * cv::norm(la, cv::NORM_L2, edges));
}

TEST(SynthGenerator, TouchingFingersHideTheirGaps) {
  SynthOptions o = options(61);
  o.hand.touching_probability = 1.0;
  const SynthGenerator gen(o);
  for (int i = 0; i < 3; ++i) {
    const SynthFrame f = gen.frame(i);
    int hidden = 0;
    for (int g = 1; g < kGapCount; ++g) {
      EXPECT_TRUE(f.truth.touching[g]);
      hidden += f.truth.view.gaps[g].visibility == 1;
    }
    EXPECT_GE(hidden, 2) << "frame " << i;
  }
}

TEST(SynthGenerator, PartlyOutsidePlacement) {
  SynthOptions o = options(71);
  o.partial_probability = 1.0;
  const SynthGenerator gen(o);
  for (int i = 0; i < 3; ++i) {
    const SynthFrame f = gen.frame(i);
    EXPECT_FALSE(f.truth.view.fully_inside);
    int outside = 0;
    for (const auto& k : f.truth.view.keypoints) outside += k.visibility == 0;
    EXPECT_GE(outside, 1);
  }
}

TEST(SynthGenerator, RefusesBadOptions) {
  auto expectInvalid = [](const SynthOptions& o, const std::string& field) {
    try {
      SynthGenerator gen(o);
      ADD_FAILURE() << field;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidOptions);
      EXPECT_EQ(e.subject(), field);
    }
  };
  SynthOptions o;
  o.image_size = {32, 480};
  expectInvalid(o, "image_size");
  o = {};
  o.image_size = {9000, 480};
  expectInvalid(o, "image_size");
  o = {};
  o.motion_blur_probability = 1.5;
  expectInvalid(o, "motion_blur_probability");
  o = {};
  o.noise_sigma = -1;
  expectInvalid(o, "noise_sigma");
  o = {};
  o.camera = defaultTopDownCamera({640, 480});
  expectInvalid(o, "camera");
}

TEST(SynthGenerator, RendersA1024x768FrameQuickly) {
  const SynthGenerator gen(options(81, {1024, 768}));
  gen.frame(0);  // warm-up (allocations)
  std::vector<double> ms;
  for (int i = 1; i <= 4; ++i) {
    const auto a = std::chrono::steady_clock::now();
    gen.frame(i);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(ms.begin(), ms.end());
  RecordProperty("median_ms_per_1024x768_frame", std::to_string(ms[ms.size() / 2]));
  std::cout << "[ info ] median " << ms[ms.size() / 2]
            << " ms per 1024x768 frame (image + background + truth)\n";
  // Generous: shared build machines; the budget on an idle core is well under 100 ms.
  EXPECT_LT(ms[ms.size() / 2], 600.0);
}

}  // namespace
}  // namespace fj::core

namespace fj::core {
namespace {

// The thumb swings at its MCP, as on the labelled hands: there the MCP's median level below the
// knuckle line (index to little MCP) differs by 0.34 FW between thumbs within 25 degrees of the
// middle finger's direction and thumbs beyond 40. A thumb swinging with its metacarpal instead
// (the earlier generator) moves its MCP about 1.1 FW up along the index as it closes.
TEST(HandModel, ThumbSwingsAtItsMcp) {
  const HandOptions ho;
  std::vector<double> closed, open;
  for (int i = 0; i < 300; ++i) {
    Rng rng(123, static_cast<std::uint64_t>(i));
    const HandModel h = sampleHand(rng, ho);
    const Eigen::Vector2d im = h.fingers[1].joints[0].head<2>(),
                          lm = h.fingers[4].joints[0].head<2>();
    const Eigen::Vector2d middle =
        (h.fingers[2].tip - h.fingers[2].joints[0]).head<2>().normalized();
    const Eigen::Vector2d thumb =
        (h.fingers[0].tip - h.fingers[0].joints[1]).head<2>().normalized();
    const Eigen::Vector2d along = (lm - im).normalized();
    Eigen::Vector2d up(-along.y(), along.x());
    if (up.dot(middle) < 0.0) up = -up;
    const double level = up.dot(h.fingers[0].joints[1].head<2>() - im) / h.finger_width_mm;
    const double angle = std::acos(std::clamp(thumb.dot(middle), -1.0, 1.0)) * 180.0 / CV_PI;
    if (angle < 25.0) closed.push_back(level);
    if (angle > 40.0) open.push_back(level);
  }
  ASSERT_GE(closed.size(), 30u);
  ASSERT_GE(open.size(), 30u);
  EXPECT_LT(std::abs(medianOf(closed) - medianOf(open)), 0.5);
}

TEST(HandModel, ManyRandomHandsGiveFiniteHeightFields) {
  HandOptions ho;
  for (double touching : {0.0, 0.5, 1.0}) {
    ho.touching_probability = touching;
    for (int i = 0; i < 60; ++i) {
      Rng rng(99, static_cast<std::uint64_t>(i));
      const HandModel hand = sampleHand(rng, ho);
      EXPECT_GE(hand.hand_length_mm, 165.0);
      EXPECT_LE(hand.hand_length_mm, 205.0);
      EXPECT_GE(hand.finger_width_mm, 15.0);
      EXPECT_LE(hand.finger_width_mm, 19.0);
      EXPECT_GE(hand.thumb_abduction_deg, 10.0);
      EXPECT_LE(hand.thumb_abduction_deg, 56.0);
      Eigen::Vector2d lo, hi;
      handExtent(hand, 80.0, lo, hi);
      const HeightField f = buildHeightField(hand, lo, hi, 1.0);
      EXPECT_TRUE(cv::checkRange(f.height)) << "hand " << i;
      EXPECT_TRUE(cv::checkRange(f.bottom)) << "hand " << i;
      EXPECT_TRUE(cv::checkRange(f.footprint)) << "hand " << i;
      EXPECT_TRUE(cv::checkRange(f.gradient)) << "hand " << i;
      EXPECT_TRUE(cv::checkRange(f.albedo, true, nullptr, 0.0, 400.0)) << "hand " << i;
      double top = 0;
      cv::minMaxLoc(f.height, nullptr, &top);
      EXPECT_LT(top, hand.max_height_mm + 1.0);
    }
  }
}

}  // namespace
}  // namespace fj::core
