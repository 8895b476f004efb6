#include "detector/segmentation.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "detector/errors.h"

namespace fj::core {

int processingScale(int frame_width, const SegmentationOptions& options) {
  const double ratio = static_cast<double>(frame_width) / options.processing_width_px;
  // The nearest integer factor: the processing width stays within [0.67, 1.33] of the target
  // where possible.
  return std::max(1, static_cast<int>(std::lround(ratio)));
}

namespace {

// One output row of decimate(): dst[3 x + c] = mean_of[sum of the scale column sums of channel c
// in block x]. S is the block width when known at compile time, 0 for `scale`.
template <int S>
void blockMeansRow(const unsigned short* column_sum, const unsigned char* mean_of, int w, int scale,
                   unsigned char* dst) {
  const int n = S > 0 ? S : scale;
  const unsigned short* block = column_sum;
  for (int x = 0; x < w; ++x, block += 3 * n, dst += 3)
    for (int c = 0; c < 3; ++c) {
      int sum = 0;
      for (int j = 0; j < n; ++j) sum += block[3 * j + c];
      dst[c] = mean_of[static_cast<std::size_t>(sum)];
    }
}

}  // namespace

cv::Mat decimate(const cv::Mat& bgr, int scale) {
  if (scale <= 1) return bgr;
  CV_Assert(bgr.type() == CV_8UC3);
  const int w = bgr.cols / scale, h = bgr.rows / scale;
  cv::Mat out;
  if (scale == 2 || scale > 16) {
    // OpenCV vectorises its 2x2 area path (and rounds it half up); larger factors fall back to a
    // per-pixel loop over all scale x scale source offsets, which the separable sums below beat.
    // Beyond 16 those sums would overflow 16 bits (16 x 16 x 255 still fits): such factors
    // (frames over 6000 px wide) are rare enough for OpenCV's generic path.
    cv::resize(bgr(cv::Rect(0, 0, w * scale, h * scale)), out, cv::Size(w, h), 0, 0,
               cv::INTER_AREA);
    return out;
  }
  out.create(h, w, CV_8UC3);
  // The mean of a block exactly as OpenCV's integer area path rounds it: sum * (1 / area) in
  // float, rounded to nearest, so the output is the same bit for bit.
  const int area = scale * scale;
  const float inv_area = 1.f / static_cast<float>(area);
  std::vector<unsigned char> mean_of(static_cast<std::size_t>(area * 255 + 1));
  for (std::size_t sum = 0; sum < mean_of.size(); ++sum)
    mean_of[sum] = cv::saturate_cast<unsigned char>(static_cast<float>(sum) * inv_area);
  const int n = 3 * w * scale;  // values of a source row that are used
  std::vector<unsigned short> column_sum(static_cast<std::size_t>(n));
  for (int y = 0; y < h; ++y) {
    const unsigned char* src = bgr.ptr<unsigned char>(y * scale);
    for (int i = 0; i < n; ++i) column_sum[i] = src[i];
    for (int k = 1; k < scale; ++k) {
      src = bgr.ptr<unsigned char>(y * scale + k);
      for (int i = 0; i < n; ++i)
        column_sum[i] = static_cast<unsigned short>(column_sum[i] + src[i]);
    }
    auto* dst = out.ptr<unsigned char>(y);
    // The usual factors with the block width known to the compiler (the sums unrolled).
    if (scale == 3)  // 1024 and 1280 px wide frames
      blockMeansRow<3>(column_sum.data(), mean_of.data(), w, scale, dst);
    else if (scale == 5)  // 1920 px
      blockMeansRow<5>(column_sum.data(), mean_of.data(), w, scale, dst);
    else
      blockMeansRow<0>(column_sum.data(), mean_of.data(), w, scale, dst);
  }
  return out;
}

RateOfChangeLut::RateOfChangeLut(const SegmentationOptions& o)
    : t_(o.ratio_threshold),
      t_core_(o.core_ratio_threshold),
      offset_(o.ratio_offset),
      table_(256 * 256) {
  for (int a = 0; a < 256; ++a)
    for (int b = 0; b < 256; ++b) {
      const double hi = std::max(a, b) + offset_, lo = std::max(std::min(a, b) + offset_, 1e-9);
      unsigned short v = hi > t_ * lo ? static_cast<unsigned short>(std::abs(a - b)) : 0;
      if (hi > t_core_ * lo) v |= kCoreBit;
      table_[static_cast<std::size_t>(a * 256 + b)] = v;
    }
}

SegmentationResult segmentHand(const cv::Mat& small_bgr, const TableModel& table,
                               const RateOfChangeLut& lut, const SegmentationOptions& options) {
  CV_Assert(small_bgr.type() == CV_8UC3);
  if (table.image.size() != small_bgr.size())
    throw Error(ErrorCode::SizeMismatch, "background",
                "background model is " + std::to_string(table.image.cols) + "x" +
                    std::to_string(table.image.rows) + " px but the frame is " +
                    std::to_string(small_bgr.cols) + "x" + std::to_string(small_bgr.rows) + " px");
  SegmentationResult r;
  const int w = small_bgr.cols, h = small_bgr.rows;
  r.change.create(h, w, CV_8U);
  r.raw_mask.create(h, w, CV_8U);

  // A frame's noise raises the threshold so that sensor noise alone never reaches it.
  r.change_threshold =
      std::max(options.min_change, options.noise_factor * table.noise_sigma * std::sqrt(3.0));
  const int threshold = static_cast<int>(std::ceil(r.change_threshold));
  // Chromaticity test without division: |a_c * Sb - b_c * Sa| > k * Sa * Sb (fixed point k/1024).
  const long long chroma_k = std::lround(options.chroma_threshold * 1024.0);
  const int off = static_cast<int>(std::lround(options.ratio_offset));
  const unsigned short* t = lut.data();
  r.core_mask.create(h, w, CV_8U);
  const int chroma_min_sum = 3 * 40;  // chromaticity of very dark pixels is only noise
  // Sensor noise moves a channel's chromaticity by about sigma / S (S the pixel's summed grey
  // levels): the chromaticity change must also exceed chroma_noise_factor times that, or a noisy
  // dark table turns into speckle. In the fixed-point test below: |d| * 1024 > factor sigma 1024
  // Sa, with d = a_c Sb - b_c Sa.
  const long long chroma_noise =
      std::llround(options.chroma_noise_factor * table.noise_sigma * 1024.0);
  const long long shadow_k = std::lround(options.shadow_chroma_threshold * 1024.0);
  const long long shadow_min = std::lround(options.shadow_min_brightness * 1024.0);
  // Shadow removal as in background subtraction (a shadow darkens the stored empty table and keeps
  // its chromaticity: Horprasert, Harwood and Davis 1999; Cucchiara et al. 2003). Only against a
  // stored frame: a table estimated from the border is too coarse a colour reference, and pale
  // nails on a white table would go with the shadows.
  const bool shadow_test = shadow_k > 0 && !table.estimated;
  // Channel c's chromaticity difference, scaled by Sa Sb: a_c Sb - b_c Sa (offset included).
  auto chromaDiff = [off](const unsigned char* a, const unsigned char* b, int c, int sa, int sb) {
    return static_cast<long long>(a[c] + off) * sb - static_cast<long long>(b[c] + off) * sa;
  };

  // Bounding box of the changed pixels: outside it the mask stays empty, so the fill and the
  // connected components below need to look only inside it.
  int fg_x0 = w, fg_x1 = -1, fg_y0 = -1, fg_y1 = -1;
  for (int y = 0; y < h; ++y) {
    const auto* a = small_bgr.ptr<unsigned char>(y);
    const auto* b = table.image.ptr<unsigned char>(y);
    auto* out = r.change.ptr<unsigned char>(y);
    auto* m = r.raw_mask.ptr<unsigned char>(y);
    auto* core = r.core_mask.ptr<unsigned char>(y);
    for (int x = 0; x < w; ++x, a += 3, b += 3) {
      const unsigned short c0 = t[a[0] * 256 + b[0]], c1 = t[a[1] * 256 + b[1]],
                           c2 = t[a[2] * 256 + b[2]];
      const int s = (c0 & 0xFF) + (c1 & 0xFF) + (c2 & 0xFF);
      out[x] = static_cast<unsigned char>(std::min(s, 255));
      bool fg = s >= threshold;
      bool shadow = false;
      if (fg && shadow_test && a[0] <= b[0] && a[1] <= b[1] && a[2] <= b[2]) {
        // Darker in every channel: a cast shadow when the colour stays the table's.
        const int sa = a[0] + a[1] + a[2] + 3 * off, sb = b[0] + b[1] + b[2] + 3 * off;
        if (sb >= chroma_min_sum && sa * 1024LL >= shadow_min * sb) {
          const long long d0 = chromaDiff(a, b, 0, sa, sb), d1 = chromaDiff(a, b, 1, sa, sb);
          shadow = std::max({std::abs(d0), std::abs(d1), std::abs(d0 + d1)}) * 1024 <=
                   std::max(shadow_k * sb, chroma_noise) * sa;
          fg = !shadow;
        }
      }
      core[x] = fg && ((c0 | c1 | c2) & RateOfChangeLut::kCoreBit) ? 255 : 0;
      // A shadow stays table: the colour test below is not asked about it.
      if (!fg && !shadow && chroma_k > 0) {
        const int sa = a[0] + a[1] + a[2] + 3 * off, sb = b[0] + b[1] + b[2] + 3 * off;
        if (sa >= chroma_min_sum && sb >= chroma_min_sum) {
          const long long lim = std::max(chroma_k * sb, chroma_noise) * sa;
          // The three channels' d sum to Sa Sb - Sb Sa = 0: the third is minus the other two.
          const long long d0 = chromaDiff(a, b, 0, sa, sb), d1 = chromaDiff(a, b, 1, sa, sb);
          fg = std::max({std::abs(d0), std::abs(d1), std::abs(d0 + d1)}) * 1024 > lim;
        }
      }
      m[x] = fg ? 255 : 0;
      if (fg) fg_x0 = std::min(fg_x0, x), fg_x1 = std::max(fg_x1, x), fg_y1 = y;
    }
    if (fg_y0 < 0 && fg_y1 == y) fg_y0 = y;
  }

  if (fg_y0 < 0) {
    r.reason = Reason::NoForeground;
    return r;
  }
  // The fill below reaches at most half its window beyond the changed pixels. The region's origin
  // is even so that the connected components scan the same 2 x 2 blocks as on the whole frame.
  const int reach = std::max(0, options.fill_median_ksize / 2);
  const int rx = std::max(0, fg_x0 - reach) & ~1, ry = std::max(0, fg_y0 - reach) & ~1;
  const cv::Rect changed(rx, ry, std::min(w, fg_x1 + reach + 1) - rx,
                         std::min(h, fg_y1 + reach + 1) - ry);

  // Fill gaps in the hand: a median filter, applied only to dark pixels near the hand (shadowed
  // skin between fingers, dark skin, hair on a dark table fail the ratio test). On a 0/255 mask
  // the k x k median (replicated border) is set exactly where at least (k k + 1) / 2 of the
  // window is, counted by a box sum; such a pixel always lies near the hand.
  if (options.fill_median_ksize > 1) {
    const int k = options.fill_median_ksize;
    const int need = (k * k + 1) / 2 * 255;
    cv::Mat count, grey;
    // The box filter reads the frame around the region (all empty) or replicates its edge, as the
    // median on the whole frame does.
    cv::boxFilter(r.raw_mask(changed), count, CV_32S, cv::Size(k, k), cv::Point(-1, -1), false,
                  cv::BORDER_REPLICATE);
    cv::cvtColor(small_bgr(changed), grey, cv::COLOR_BGR2GRAY);
    for (int y = 0; y < changed.height; ++y) {
      const int* n = count.ptr<int>(y);
      const auto* g = grey.ptr<unsigned char>(y);
      auto* m = r.raw_mask.ptr<unsigned char>(changed.y + y) + changed.x;
      for (int x = 0; x < changed.width; ++x)
        if (n[x] >= need && g[x] < options.fill_dark_level) m[x] = 255;
    }
  }

  // The hand is the largest coherent object.
  cv::Mat labels, stats, centroids;
  const int n =
      cv::connectedComponentsWithStats(r.raw_mask(changed), labels, stats, centroids, 8, CV_32S);
  int best = 0, best_area = 0;
  for (int i = 1; i < n; ++i) {
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area > best_area) best_area = area, best = i;
  }
  if (best == 0) {
    r.reason = Reason::NoForeground;
    return r;
  }
  const double min_area = options.min_hand_area_fraction * w * h;
  if (best_area < min_area) {
    r.reason = Reason::HandTooSmall;
    r.area_px = best_area;
    return r;
  }
  cv::Rect box(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
               stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
  cv::Mat component;
  cv::compare(labels(box), best, component, cv::CMP_EQ);
  box += changed.tl();
  if (options.refine_boundary) {
    // Between the certain hand (core ratio) and the certain table (well outside anything that
    // changed) lies a band of soft cast shadow, pale nail and mixed pixels. Flooding the colour
    // gradient from both seeds (watershed) puts the boundary on the strongest edge in that band:
    // skin to shadow is sharp, shadow to table soft, nail to table sharp.
    const int margin = 3;
    const cv::Rect roi =
        (box + cv::Size(2 * margin, 2 * margin) - cv::Point(margin, margin)) & cv::Rect(0, 0, w, h);
    cv::Mat comp_roi = cv::Mat::zeros(roi.size(), CV_8U);
    component.copyTo(comp_roi(box - roi.tl()));
    cv::Mat seed_hand, seed_table;
    cv::bitwise_and(r.core_mask(roi), comp_roi, seed_hand);
    cv::erode(seed_hand, seed_hand, cv::Mat());
    const int core_px = cv::countNonZero(seed_hand);
    if (core_px > 0.3 * best_area) {
      cv::dilate(comp_roi, seed_table, cv::Mat(), cv::Point(-1, -1), 2);
      cv::Mat markers(roi.size(), CV_32S, cv::Scalar(0));
      markers.setTo(1, seed_table == 0);
      markers.setTo(2, seed_hand);
      // watershed() overwrites the outermost pixel ring with boundary labels: pad by one pixel so
      // that a hand touching the image edge keeps touching it.
      cv::Mat img, padded;
      cv::copyMakeBorder(small_bgr(roi), img, 1, 1, 1, 1, cv::BORDER_REPLICATE);
      cv::copyMakeBorder(markers, padded, 1, 1, 1, 1, cv::BORDER_REPLICATE);
      cv::watershed(img, padded);
      cv::Mat hand = padded(cv::Rect(1, 1, roi.width, roi.height)) == 2;
      // Keep the connected piece that holds the seed.
      cv::Mat lab2, st2, ce2;
      const int n2 = cv::connectedComponentsWithStats(hand, lab2, st2, ce2, 8, CV_32S);
      int b2 = 0, a2 = 0;
      for (int i = 1; i < n2; ++i)
        if (st2.at<int>(i, cv::CC_STAT_AREA) > a2) a2 = st2.at<int>(i, cv::CC_STAT_AREA), b2 = i;
      if (b2 > 0 && a2 >= min_area) {
        box = cv::Rect(st2.at<int>(b2, cv::CC_STAT_LEFT), st2.at<int>(b2, cv::CC_STAT_TOP),
                       st2.at<int>(b2, cv::CC_STAT_WIDTH), st2.at<int>(b2, cv::CC_STAT_HEIGHT));
        cv::compare(lab2(box), b2, component, cv::CMP_EQ);
        box += roi.tl();
      }
    }
  }
  // Trace the outer boundary of that component inside its bounding box, then fill it: holes
  // (rings, reflections, nail polish) belong to the hand.
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(component, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, box.tl());
  if (contours.empty()) {
    r.reason = Reason::NoForeground;
    return r;
  }
  auto largest = std::max_element(contours.begin(), contours.end(),
                                  [](const auto& p, const auto& q) { return p.size() < q.size(); });
  r.contour = std::move(*largest);
  r.mask = cv::Mat::zeros(h, w, CV_8U);
  const std::vector<std::vector<cv::Point>> one = {r.contour};
  cv::drawContours(r.mask, one, 0, cv::Scalar(255), cv::FILLED);
  r.area_px = cv::countNonZero(r.mask(box));
  r.found = true;
  return r;
}

}  // namespace fj::core
