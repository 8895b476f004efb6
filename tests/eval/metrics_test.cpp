#include "eval/metrics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fj::core {
namespace {

TEST(PointSlots, OrderAndNames) {
  const auto& s = pointSlots();
  EXPECT_EQ(s[0].name, "thumb_mcp");
  EXPECT_EQ(s[5].name, "thumb_ip");
  EXPECT_EQ(s[5].kind_name, "pip");
  EXPECT_EQ(s[10].name, "index_dip");
  EXPECT_EQ(s[14].name, "thumb_tip");
  EXPECT_EQ(s[19].name, "gap_thumb_index");
  EXPECT_TRUE(s[22].is_gap);
  EXPECT_EQ(s[22].gap, Gap::RingLittle);
  EXPECT_EQ(pointSlotIndex("ring_pip"), 8);
  EXPECT_FALSE(pointSlotIndex("thumb_dip"));
}

TEST(PointError, AlongAndAcrossTheFinger) {
  // Finger pointing down the image (base at the top, tip below): +w is towards the tip.
  const cv::Point2d down(0, 1);
  PointError e = pointError({100, 105}, {100, 100}, down, 10.0);
  EXPECT_DOUBLE_EQ(e.d_px, 5.0);
  EXPECT_DOUBLE_EQ(e.w_px, 5.0);
  EXPECT_NEAR(e.h_px, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.d_fw, 0.5);
  EXPECT_DOUBLE_EQ(e.w_fw, 0.5);
  // Across: n = direction turned +90 deg in image coordinates: (0, 1) -> (-1, 0).
  e = pointError({103, 100}, {100, 100}, down, 10.0);
  EXPECT_DOUBLE_EQ(e.d_px, 3.0);
  EXPECT_NEAR(e.w_px, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(e.h_px, -3.0);
  EXPECT_DOUBLE_EQ(e.h_fw, -0.3);
  // Detection short of the truth (towards the base): negative w.
  e = pointError({100, 96}, {100, 100}, down, 10.0);
  EXPECT_DOUBLE_EQ(e.w_px, -4.0);
}

TEST(PointError, DirectionIsNormalisedAndDiagonal) {
  const PointError a = pointError({1, 0}, {0, 0}, {0, 7}, 2.0);
  EXPECT_DOUBLE_EQ(a.h_px, -1.0);
  const PointError b = pointError({1, 0}, {0, 0}, {1, 1}, 2.0);
  EXPECT_NEAR(b.w_px, 1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.h_px, -1.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.w_px * b.w_px + b.h_px * b.h_px, b.d_px * b.d_px, 1e-12);
}

TEST(PointError, ZeroDirectionAndUnknownWidth) {
  const PointError e = pointError({0, -2}, {0, 0}, {0, 0}, 0.0);  // taken as (0, -1): up
  EXPECT_DOUBLE_EQ(e.w_px, 2.0);
  EXPECT_TRUE(std::isnan(e.d_fw));
}

TEST(Statistics, Percentiles) {
  EXPECT_DOUBLE_EQ(percentile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_NEAR(percentile({1, 2, 3, 4}, 0.9), 3.7, 1e-12);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(percentile({7}, 0.9), 7.0);
  EXPECT_TRUE(std::isnan(percentile({}, 0.5)));
}

TEST(Statistics, MeanAndSampleSd) {
  const MeanSd m = meanSd({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(m.n, 8);
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_NEAR(m.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_EQ(meanSd({3}).sd, 0.0);
}

TEST(Bins, PixelBinsWithFailureBin) {
  // Upper edges are inclusive: 5 is in 0-5, 30 within 30 px; beyond 30 is the failure bin.
  const std::vector<double> v = {0, 5, 5.1, -7, 30, 30.5};
  const std::vector<double> s = absBinShares(v, pxBinEdges());
  ASSERT_EQ(s.size(), 7u);
  EXPECT_DOUBLE_EQ(s[0], 2.0 / 6);
  EXPECT_DOUBLE_EQ(s[1], 2.0 / 6);
  EXPECT_DOUBLE_EQ(s[2], 0.0);
  EXPECT_DOUBLE_EQ(s[5], 1.0 / 6);
  EXPECT_DOUBLE_EQ(s[6], 1.0 / 6);
  double sum = 0;
  for (double x : s) sum += x;
  EXPECT_DOUBLE_EQ(sum, 1.0);
  EXPECT_EQ(binLabels(pxBinEdges(), "px").front(), "0-5px");
  EXPECT_EQ(binLabels(pxBinEdges(), "px").back(), "gt30px");
  EXPECT_EQ(binLabels(fwBinEdges(), "fw").size(), 6u);
  EXPECT_EQ(binLabels(fwBinEdges(), "fw")[4], "0.4-0.5fw");
}

TEST(Bins, FingerWidthBins) {
  const std::vector<double> s =
      absBinShares({0.05, 0.1, 0.15, 0.45, 0.5, 0.51, -0.7, 2.0}, fwBinEdges());
  ASSERT_EQ(s.size(), 6u);
  EXPECT_DOUBLE_EQ(s[0], 2.0 / 8);
  EXPECT_DOUBLE_EQ(s[1], 1.0 / 8);
  EXPECT_DOUBLE_EQ(s[4], 2.0 / 8);
  EXPECT_DOUBLE_EQ(s[5], 3.0 / 8);
  EXPECT_DOUBLE_EQ(shareWithin({0.05, 0.1, 0.15, 0.45, 0.5, 0.51, -0.7, 2.0}, 0.5), 5.0 / 8);
}

TEST(Bins, SignedHistogram) {
  const SignedHistogram h = signedHistogram({-30, -29.9, 0, 29.99, 30, 31, -45, NAN}, 30, 5);
  ASSERT_EQ(h.shares.size(), 12u);
  EXPECT_EQ(h.n, 7);  // NaN left out
  EXPECT_DOUBLE_EQ(h.shares[0], 2.0 / 7);
  EXPECT_DOUBLE_EQ(h.shares[6], 1.0 / 7);
  EXPECT_DOUBLE_EQ(h.shares[11], 2.0 / 7);
  EXPECT_DOUBLE_EQ(h.failure, 2.0 / 7);
}

TEST(Bins, CumulativeCurve) {
  const auto c = cumulativeCurve({1, -2, 3}, 3, 1);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].y, 0.0);
  EXPECT_DOUBLE_EQ(c[1].y, 1.0 / 3);
  EXPECT_DOUBLE_EQ(c[2].y, 2.0 / 3);
  EXPECT_DOUBLE_EQ(c[3].x, 3.0);
  EXPECT_DOUBLE_EQ(c[3].y, 1.0);
}

TEST(Statistics, ErrorStatsLeaveOutUnknownWidths) {
  const ErrorStats s = errorStats({-10, 20, 40}, {-0.2, 0.4, NAN});
  EXPECT_EQ(s.n, 3);
  EXPECT_EQ(s.fw.n, 2);
  EXPECT_DOUBLE_EQ(s.px.mean, 50.0 / 3);
  EXPECT_DOUBLE_EQ(s.median_abs_px, 20.0);
  EXPECT_DOUBLE_EQ(s.max_abs_px, 40.0);
  EXPECT_DOUBLE_EQ(s.within_30px, 2.0 / 3);
  EXPECT_DOUBLE_EQ(s.within_0_25fw, 0.5);
  EXPECT_DOUBLE_EQ(s.within_0_5fw, 1.0);
  EXPECT_DOUBLE_EQ(s.bins_px.back(), 1.0 / 3);
  const ErrorStats empty = errorStats({}, {});
  EXPECT_EQ(empty.n, 0);
  EXPECT_TRUE(std::isnan(empty.median_abs_px));
  EXPECT_TRUE(std::isnan(empty.within_30px));
}

TEST(Boxes, EachBoxUsedOnceWithBestMatching) {
  // A lies in both boxes, B only in the first: a greedy match of A to the first box would leave B
  // out; the maximum matching places both.
  const std::vector<cv::Rect2d> boxes = {{0, 0, 10, 10}, {5, 0, 10, 10}};
  EXPECT_EQ(matchPointsToBoxes({{7, 5}, {2, 5}}, boxes), 2);
  // Two tips in one box count once.
  EXPECT_EQ(matchPointsToBoxes({{1, 1}, {2, 2}}, {{0, 0, 3, 3}}), 1);
  // The border is inside; outside is not.
  EXPECT_EQ(matchPointsToBoxes({{10, 10}}, {{0, 0, 10, 10}}), 1);
  EXPECT_EQ(matchPointsToBoxes({{10.5, 10}}, {{0, 0, 10, 10}}), 0);
  EXPECT_EQ(matchPointsToBoxes({}, boxes), 0);
}

TEST(Jitter, SdAroundTheMeanAndLargestAdjacentStep) {
  const Jitter j = jitter(
      {cv::Point2d(0, 0), cv::Point2d(2, 0), std::nullopt, cv::Point2d(4, 0), cv::Point2d(2, 0)});
  EXPECT_EQ(j.frames, 4);
  EXPECT_DOUBLE_EQ(j.mean.x, 2.0);
  EXPECT_DOUBLE_EQ(j.sd_x_px, std::sqrt(8.0 / 3.0));
  EXPECT_DOUBLE_EQ(j.sd_y_px, 0.0);
  EXPECT_DOUBLE_EQ(j.sd_px, std::sqrt(8.0 / 3.0));
  EXPECT_EQ(j.steps, 2);  // pairs across the missing frame are not steps
  EXPECT_DOUBLE_EQ(j.max_step_px, 2.0);
  const Jitter still = jitter({cv::Point2d(5, 5), cv::Point2d(5, 5), cv::Point2d(5, 5)});
  EXPECT_DOUBLE_EQ(still.sd_px, 0.0);
  EXPECT_DOUBLE_EQ(still.max_step_px, 0.0);
  const Jitter none = jitter({std::nullopt});
  EXPECT_EQ(none.frames, 0);
  EXPECT_TRUE(std::isnan(none.sd_px));
}

TEST(Jitter, TwoDimensionalSd) {
  const Jitter j = jitter({cv::Point2d(0, 0), cv::Point2d(3, 4)});
  EXPECT_DOUBLE_EQ(j.max_step_px, 5.0);
  // sum |p - mean|^2 = 2 * 2.5^2, / (n - 1) = 12.5
  EXPECT_DOUBLE_EQ(j.sd_px, std::sqrt(12.5));
}

}  // namespace
}  // namespace fj::core
