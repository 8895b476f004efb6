// Stage 1: the table model and the rate-of-change segmentation on constructed frames.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "detector/background.h"
#include "detector/errors.h"
#include "detector/segmentation.h"
#include "synthetic_hand.h"

namespace fj::core {
namespace {

using test::drawSyntheticHand;
using test::SyntheticHandOptions;

// Share of the drawn hand found, and share of the found area that was drawn.
std::pair<double, double> overlap(const cv::Mat& found, const cv::Mat& truth) {
  cv::Mat both;
  cv::bitwise_and(found, truth, both);
  const double inter = cv::countNonZero(both);
  return {inter / std::max(1, cv::countNonZero(truth)),
          inter / std::max(1, cv::countNonZero(found))};
}

TableModel storedTable(const cv::Mat& background, double noise) {
  TableModel t;
  t.image = background;
  t.noise_sigma = noise;
  return t;
}

TEST(Segmentation, LightTableHandDarker) {
  const auto h = drawSyntheticHand();
  const SegmentationOptions o;
  const SegmentationResult r =
      segmentHand(h.image, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  ASSERT_TRUE(r.found);
  const auto [recall, precision] = overlap(r.mask, h.mask);
  EXPECT_GT(recall, 0.97);
  EXPECT_GT(precision, 0.97);
  EXPECT_FALSE(r.contour.empty());
}

TEST(Segmentation, DarkTableHandBrighter) {
  SyntheticHandOptions so;
  so.dark_table = true;
  const auto h = drawSyntheticHand(so);
  const SegmentationOptions o;
  const SegmentationResult r =
      segmentHand(h.image, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  ASSERT_TRUE(r.found);
  const auto [recall, precision] = overlap(r.mask, h.mask);
  EXPECT_GT(recall, 0.97);
  EXPECT_GT(precision, 0.97);
}

TEST(Segmentation, SensorNoiseAloneDoesNotReachTheThreshold) {
  // A frame of the empty table with strong noise against its stored frame: the threshold rises
  // with the noise so that (almost) nothing is taken for hand.
  SyntheticHandOptions so;
  so.dark_table = true;
  so.noise_sigma = 4.0;
  const auto h = drawSyntheticHand(so);
  cv::Mat frame;
  cv::Mat noise(h.background.size(), CV_16SC3);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, 4.0);
  h.background.convertTo(frame, CV_16SC3);
  frame += noise;
  frame.convertTo(frame, CV_8UC3);
  const SegmentationOptions o;
  const SegmentationResult r =
      segmentHand(frame, storedTable(h.background, 4.0 * std::sqrt(2.0)), RateOfChangeLut(o), o);
  EXPECT_FALSE(r.found);
  EXPECT_LT(cv::countNonZero(r.raw_mask), 0.01 * frame.total());  // isolated speckle at most
  EXPECT_GT(r.change_threshold, o.min_change);                    // raised by the noise
}

TEST(Segmentation, MedianFillBridgesADarkLineAcrossAFinger) {
  // On a dark table a dark line across the middle finger (dark skin, a hair) fails the change
  // test; the median fill near the hand closes it.
  SyntheticHandOptions so;
  so.dark_table = true;
  auto h = drawSyntheticHand(so);
  const cv::Point2f a = h.pip[2] + cv::Point2f(-20.f, 8.f), b = h.pip[2] + cv::Point2f(20.f, 8.f);
  cv::line(h.image, a, b, cv::Scalar(36, 38, 35), 1);
  const cv::Point probe(static_cast<int>(std::lround(h.pip[2].x)),
                        static_cast<int>(std::lround(h.pip[2].y + 8.f)));
  SegmentationOptions o;
  o.fill_median_ksize = 1;
  const SegmentationResult off =
      segmentHand(h.image, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  EXPECT_EQ(off.raw_mask.at<unsigned char>(probe), 0);
  o.fill_median_ksize = 5;
  const SegmentationResult on =
      segmentHand(h.image, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  EXPECT_EQ(on.raw_mask.at<unsigned char>(probe), 255);
}

TEST(Segmentation, SoftShadowIsNotHand) {
  // A soft cast shadow beside the hand on a light table: the boundary refinement puts the edge on
  // the skin, not on the shadow's fading rim.
  auto h = drawSyntheticHand();
  cv::Mat shadow;
  cv::Mat shifted = cv::Mat::zeros(h.mask.size(), CV_8U);
  h.mask(cv::Rect(0, 0, h.mask.cols - 7, h.mask.rows - 5))
      .copyTo(shifted(cv::Rect(7, 5, h.mask.cols - 7, h.mask.rows - 5)));
  shifted.convertTo(shadow, CV_32F, 1.0 / 255.0);
  cv::GaussianBlur(shadow, shadow, cv::Size(0, 0), 3.0);
  cv::Mat img;
  h.image.convertTo(img, CV_32FC3);
  std::vector<cv::Mat> ch;
  cv::split(img, ch);
  for (auto& c : ch) {
    cv::Mat factor = 1.0 - 0.35 * shadow;
    factor.setTo(1.0, h.mask);  // the shadow falls on the table only
    c = c.mul(factor);
  }
  cv::merge(ch, img);
  img.convertTo(img, CV_8UC3);
  const SegmentationOptions o;
  const SegmentationResult r =
      segmentHand(img, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  ASSERT_TRUE(r.found);
  const auto [recall, precision] = overlap(r.mask, h.mask);
  EXPECT_GT(recall, 0.95);
  EXPECT_GT(precision, 0.93);
}

// The hand's drawn frame with the table darkened, colour kept, between its fingers (inside its
// convex hull, outside the hand) to `factor`: the deep shadow of the slits on a light table.
cv::Mat shadowBetweenTheFingers(const test::SyntheticHand& h, double factor) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(h.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<cv::Point> all;
  for (const auto& c : contours) all.insert(all.end(), c.begin(), c.end());
  std::vector<cv::Point> hull;
  cv::convexHull(all, hull);
  cv::Mat slits = cv::Mat::zeros(h.mask.size(), CV_8U);
  cv::fillConvexPoly(slits, hull, cv::Scalar(255));
  slits.setTo(0, h.mask);
  cv::Mat img = h.image.clone();
  cv::Mat dark;
  img.convertTo(dark, -1, factor);
  dark.copyTo(img, slits);
  return img;
}

TEST(Segmentation, ShadowBetweenTheFingersIsTable) {
  // Against the stored empty table, the slits' shadow (darker in every channel, the table's colour)
  // is table: the fingers stay apart. The shadow is deep enough to pass for certain hand by its
  // ratio alone (1 / 0.55 > core_ratio_threshold), so without the test it joins the hand.
  const auto h = drawSyntheticHand();
  const cv::Mat img = shadowBetweenTheFingers(h, 0.55);
  SegmentationOptions o;
  const SegmentationResult r =
      segmentHand(img, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  ASSERT_TRUE(r.found);
  const auto [recall, precision] = overlap(r.mask, h.mask);
  EXPECT_GT(recall, 0.97);
  EXPECT_GT(precision, 0.97);

  o.shadow_chroma_threshold = 0.0;  // off: the slits are taken for hand
  const SegmentationResult off =
      segmentHand(img, storedTable(h.background, 1.5), RateOfChangeLut(o), o);
  ASSERT_TRUE(off.found);
  EXPECT_LT(overlap(off.mask, h.mask).second, 0.9);
}

TEST(Segmentation, ShadowTestNeedsAStoredTable) {
  // Against a table estimated from the frame's border the colour reference is too coarse for the
  // shadow test (pale nails on a white table would go with the shadows): it is not applied, and
  // the result is the one with the test switched off.
  const auto h = drawSyntheticHand();
  const cv::Mat img = shadowBetweenTheFingers(h, 0.55);
  SegmentationOptions o;
  const TableModel estimated = estimateTableFromBorder(img, o.border_fraction);
  ASSERT_TRUE(estimated.estimated);
  const SegmentationResult on = segmentHand(img, estimated, RateOfChangeLut(o), o);
  o.shadow_chroma_threshold = 0.0;
  const SegmentationResult off = segmentHand(img, estimated, RateOfChangeLut(o), o);
  ASSERT_TRUE(on.found);
  ASSERT_TRUE(off.found);
  EXPECT_EQ(cv::countNonZero(on.mask != off.mask), 0);
}

TEST(Segmentation, PaleSkinOnAGreyTableOfItsBrightnessIsHand) {
  // The palest skin (RGB 217, 182, 161) lit as brightly as a neutral grey table (205, 201, 198):
  // no channel changes by the ratio threshold (1.23 at most), only the colour does (chromaticity
  // 0.048 apart). Against the stored table and against one estimated from the border, the
  // chromaticity test makes it hand; at 0.055 (the earlier threshold) most of it was table.
  const auto h = drawSyntheticHand();
  cv::Mat table(h.mask.size(), CV_8UC3, cv::Scalar(198, 201, 205));
  cv::Mat img = table.clone();
  img.setTo(cv::Scalar(161, 182, 217), h.mask);
  cv::RNG rng(7);
  for (cv::Mat* m : {&table, &img}) {
    cv::Mat noise(m->size(), CV_16SC3);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, 1.5);
    cv::Mat sum;
    cv::add(*m, noise, sum, cv::noArray(), CV_16SC3);
    sum.convertTo(*m, CV_8UC3);
  }
  SegmentationOptions o;
  for (const TableModel& t :
       {storedTable(table, 1.5), estimateTableFromBorder(img, o.border_fraction)}) {
    SCOPED_TRACE(t.estimated ? "estimated table" : "stored table");
    const SegmentationResult r = segmentHand(img, t, RateOfChangeLut(o), o);
    ASSERT_TRUE(r.found);
    const auto [recall, precision] = overlap(r.mask, h.mask);
    EXPECT_GT(recall, 0.97);
    EXPECT_GT(precision, 0.97);
    SegmentationOptions earlier = o;
    earlier.chroma_threshold = 0.055;
    const SegmentationResult missed = segmentHand(img, t, RateOfChangeLut(earlier), earlier);
    EXPECT_LT(cv::countNonZero(missed.raw_mask & h.mask), 0.5 * cv::countNonZero(h.mask));
  }
}

TEST(Segmentation, ObjectTooSmallForAHand) {
  cv::Mat bg(300, 400, CV_8UC3, cv::Scalar(220, 222, 225));
  cv::Mat img = bg.clone();
  cv::circle(img, cv::Point(200, 150), 10, cv::Scalar(110, 140, 190), cv::FILLED);
  const SegmentationOptions o;
  const SegmentationResult r = segmentHand(img, storedTable(bg, 1.0), RateOfChangeLut(o), o);
  EXPECT_FALSE(r.found);
  ASSERT_TRUE(r.reason.has_value());
  EXPECT_EQ(*r.reason, Reason::HandTooSmall);
}

TEST(Segmentation, TableOfAnotherSizeThrowsNamingTheBackground) {
  const auto h = drawSyntheticHand();
  const SegmentationOptions o;
  cv::Mat small;
  cv::resize(h.background, small, cv::Size(200, 150));
  try {
    segmentHand(h.image, storedTable(small, 1.0), RateOfChangeLut(o), o);
    FAIL() << "expected Error(SizeMismatch)";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::SizeMismatch);
    EXPECT_EQ(e.subject(), "background");
  }
}

TEST(Segmentation, RateOfChangeTable) {
  const SegmentationOptions o;  // t = 1.25, offset 6, core 1.6
  const RateOfChangeLut lut(o);
  auto at = [&](int a, int b) { return lut.data()[a * 256 + b]; };
  EXPECT_EQ(at(100, 100), 0);
  EXPECT_EQ(at(110, 100), 0);          // 116 / 106 < 1.25: no change
  EXPECT_EQ(at(140, 100) & 0xFF, 40);  // 146 / 106 > 1.25: the size of the change
  EXPECT_EQ(at(140, 100) & RateOfChangeLut::kCoreBit, 0);  // but not certain hand
  EXPECT_NE(at(200, 100) & RateOfChangeLut::kCoreBit, 0);  // 206 / 106 > 1.6
  EXPECT_EQ(at(100, 140) & 0xFF, 40);                      // darker and brighter alike
  EXPECT_TRUE(lut.matches(o));
}

TEST(Segmentation, ProcessingScaleIsTheNearestFactor) {
  const SegmentationOptions o;  // 400 px
  EXPECT_EQ(processingScale(100, o), 1);
  EXPECT_EQ(processingScale(400, o), 1);
  EXPECT_EQ(processingScale(640, o), 2);
  EXPECT_EQ(processingScale(1024, o), 3);
  EXPECT_EQ(processingScale(1280, o), 3);
  EXPECT_EQ(processingScale(1920, o), 5);
  const cv::Mat frame(768, 1024, CV_8UC3, cv::Scalar(1, 2, 3));
  const cv::Mat small = decimate(frame, 3);
  EXPECT_EQ(small.size(), cv::Size(341, 256));
  EXPECT_EQ(small.at<cv::Vec3b>(10, 10), cv::Vec3b(1, 2, 3));
}

TEST(Segmentation, DecimationIsOpenCvsAreaAveraging) {
  // Bit for bit what cv::resize(INTER_AREA) gives for the cropped frame, rounding included.
  cv::Mat frame(203, 301, CV_8UC3);
  cv::RNG rng(7);
  rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
  for (int scale = 2; scale <= 6; ++scale) {
    const int w = frame.cols / scale, h = frame.rows / scale;
    cv::Mat expected;
    cv::resize(frame(cv::Rect(0, 0, w * scale, h * scale)), expected, cv::Size(w, h), 0, 0,
               cv::INTER_AREA);
    const cv::Mat small = decimate(frame, scale);
    ASSERT_EQ(small.size(), expected.size()) << "scale " << scale;
    EXPECT_EQ(cv::norm(small, expected, cv::NORM_INF), 0.0) << "scale " << scale;
  }
}

TEST(TableFromBorder, GradientTableWithAForearmOnOneEdge) {
  // A lit table with a gradient, a hand and a forearm across a third of the top edge: the robust
  // border fit recovers the table everywhere, under the hand too.
  const auto h = drawSyntheticHand();
  cv::Mat table(h.image.size(), CV_8UC3);
  for (int y = 0; y < table.rows; ++y)
    for (int x = 0; x < table.cols; ++x)
      table.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<unsigned char>(190 + x / 10),
                                            static_cast<unsigned char>(200 + y / 12),
                                            static_cast<unsigned char>(205 + (x + y) / 25));
  cv::Mat img = table.clone();
  cv::Mat skin(img.size(), CV_8UC3, cv::Scalar(118, 148, 198));
  skin.copyTo(img, h.mask);
  const TableModel m = estimateTableFromBorder(img, 0.04);
  EXPECT_TRUE(m.estimated);
  ASSERT_EQ(m.image.size(), img.size());
  double worst = 0.0;
  for (int y = 0; y < img.rows; y += 7)
    for (int x = 0; x < img.cols; x += 7)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(static_cast<double>(m.image.at<cv::Vec3b>(y, x)[c]) -
                                         table.at<cv::Vec3b>(y, x)[c]));
  EXPECT_LT(worst, 3.5);
  EXPECT_LT(m.noise_sigma, 2.0);
}

TEST(BackgroundAccumulator, MeanAndNoiseOfSeveralFrames) {
  BackgroundAccumulator acc;
  EXPECT_TRUE(acc.mean().empty());
  EXPECT_EQ(acc.noiseSigma(), 0.0);
  cv::RNG rng(3);
  for (int i = 0; i < 12; ++i) {
    cv::Mat f(60, 80, CV_16SC3, cv::Scalar(100, 120, 140));
    cv::Mat n(f.size(), CV_16SC3);
    rng.fill(n, cv::RNG::NORMAL, 0.0, 3.0);
    f += n;
    f.convertTo(f, CV_8UC3);
    acc.add(f);
  }
  EXPECT_EQ(acc.count(), 12);
  const cv::Scalar mean = cv::mean(acc.mean());
  EXPECT_NEAR(mean[0], 100.0, 0.5);
  EXPECT_NEAR(mean[2], 140.0, 0.5);
  EXPECT_NEAR(acc.noiseSigma(), 3.0, 0.5);
  try {
    acc.add(cv::Mat(50, 64, CV_8UC3, cv::Scalar(0, 0, 0)));
    FAIL() << "expected Error(SizeMismatch)";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::SizeMismatch);
  }
  acc.reset();
  EXPECT_EQ(acc.count(), 0);
}

}  // namespace
}  // namespace fj::core
