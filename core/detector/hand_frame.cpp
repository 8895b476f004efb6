#include "detector/hand_frame.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/geometry_util.h"

namespace fj::core {
namespace {

bool onBorder(const cv::Point& p, int w, int h) {
  return p.x <= 0 || p.y <= 0 || p.x >= w - 1 || p.y >= h - 1;
}

// Runs of consecutive contour points on the image edge (circular), as [first, last] index pairs.
std::vector<std::pair<int, int>> borderRuns(const std::vector<cv::Point>& contour, int w, int h) {
  const int n = static_cast<int>(contour.size());
  std::vector<std::pair<int, int>> runs;
  if (n == 0) return runs;
  int start = -1;
  // Begin at a point off the edge so no run wraps around index 0.
  int origin = 0;
  while (origin < n && onBorder(contour[origin], w, h)) ++origin;
  if (origin == n) return {{0, n - 1}};
  for (int k = 1; k <= n; ++k) {
    const int i = (origin + k) % n;
    const bool b = onBorder(contour[i], w, h) && k < n;
    if (b && start < 0) start = i;
    if (!b && start >= 0) {
      runs.push_back({start, (i + n - 1) % n});
      start = -1;
    }
  }
  return runs;
}

}  // namespace

bool principalAxes(const cv::Mat& mask, cv::Point2f& centre, cv::Point2f& main, cv::Point2f& minor,
                   double& sd_main, double& sd_minor) {
  // The moments of the mask taken as binary: OpenCV's binary mode compares every 32 x 32 tile
  // with 0 (a costly call per tile) and scales its sums by 1 / 255, which gives back exactly the
  // sums over a 0/1 image (255 k * fl(1 / 255) rounds to k for every integer k below 2^53).
  cv::Mat ones;
  cv::min(mask, 1, ones);
  const cv::Moments m = cv::moments(ones, false);
  if (m.m00 <= 0) return false;
  centre = {static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)};
  Eigen::Matrix2d cov;
  cov << m.mu20 / m.m00, m.mu11 / m.m00, m.mu11 / m.m00, m.mu02 / m.m00;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
  const Eigen::Vector2d v = es.eigenvectors().col(1);  // largest eigenvalue last
  main = {static_cast<float>(v.x()), static_cast<float>(v.y())};
  minor = {-main.y, main.x};
  sd_main = std::sqrt(std::max(0.0, es.eigenvalues()(1)));
  sd_minor = std::sqrt(std::max(0.0, es.eigenvalues()(0)));
  return true;
}

HandFrame estimateHandFrame(const SegmentationResult& seg, const HandFrameOptions& options) {
  HandFrame f;
  const cv::Mat& mask = seg.mask;
  const int w = mask.cols, h = mask.rows;
  const auto& contour = seg.contour;
  const int n = static_cast<int>(contour.size());
  cv::Point2f c0, e1, e2;
  double sd1 = 0, sd2 = 0;
  if (!principalAxes(mask, c0, e1, e2, sd1, sd2) || n < 8) {
    f.reason = Reason::NoForeground;
    return f;
  }
  const cv::Point2f mask_main = e1;  // before it is turned towards the fingers

  // Which end is the forearm? The object enters from the image edge there.
  const auto runs = borderRuns(contour, w, h);
  const double size_scale = std::sqrt(seg.area_px);  // ~ palm width scale
  int arm_run = -1;
  double arm_len = 0.0;
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    const auto [a, b] = runs[r];
    const double len = cv::norm(cv::Point2f(contour[a]) - cv::Point2f(contour[b]));
    if (len > arm_len) arm_len = len, arm_run = r;
  }
  const double palm_scale = 0.55 * size_scale;
  if (arm_run >= 0 && arm_len > options.border_contact_fraction * palm_scale) {
    const auto [a, b] = runs[arm_run];
    const cv::Point2f arm_mid = 0.5f * (cv::Point2f(contour[a]) + cv::Point2f(contour[b]));
    if (dot(arm_mid - c0, e1) > 0) e1 = -e1;
    f.forearm_at_border = true;
  } else {
    // No forearm at the edge: the finger end is where the deep concavities (gaps) are.
    std::vector<int> hull;
    cv::convexHull(contour, hull, false, false);
    std::vector<cv::Vec4i> defects;
    if (hull.size() > 3) {
      std::sort(hull.begin(), hull.end());
      try {
        cv::convexityDefects(contour, hull, defects);
      } catch (const cv::Exception&) {
        defects.clear();
      }
    }
    double side = 0.0, weight = 0.0;
    for (const auto& d : defects) {
      const double depth = d[3] / 256.0;
      if (depth < 0.12 * size_scale) continue;
      // Each deep gap votes with its depth for its side: three or four gaps between the long
      // fingers lie beyond the centre, the thumb's web (deep, but one) often behind it.
      side += dot(cv::Point2f(contour[d[2]]) - c0, e1) > 0 ? depth : -depth;
      weight += depth;
    }
    if (weight <= 0.0) {
      f.reason = Reason::WristNotFound;
      return f;
    }
    if (side < 0) e1 = -e1;
  }
  e2 = {-e1.y, e1.x};

  // Width profile along the main axis; the wrist is the narrowest place between the forearm end
  // and the widest part of the hand.
  float umin = 1e9f, umax = -1e9f;
  for (const auto& p : contour) {
    const float u = dot(cv::Point2f(p) - c0, e1);
    umin = std::min(umin, u);
    umax = std::max(umax, u);
  }
  const int bins = std::max(2, static_cast<int>(std::ceil(umax - umin)) + 1);
  std::vector<double> width(static_cast<std::size_t>(bins), 0.0);
  const cv::Rect box = cv::boundingRect(contour);
  for (int y = box.y; y < box.y + box.height; ++y) {
    const auto* row = mask.ptr<unsigned char>(y);
    const float vy = (static_cast<float>(y) - c0.y) * e1.y;
    for (int x = box.x; x < box.x + box.width; ++x) {
      if (!row[x]) continue;
      const int b = static_cast<int>((static_cast<float>(x) - c0.x) * e1.x + vy - umin);
      if (b >= 0 && b < bins) width[static_cast<std::size_t>(b)] += 1.0;
    }
  }
  std::vector<double> smooth(width.size(), 0.0);
  const int half = std::max(1, static_cast<int>(0.02 * size_scale));
  for (int i = 0; i < bins; ++i) {
    double s = 0.0;
    int cnt = 0;
    for (int j = std::max(0, i - half); j <= std::min(bins - 1, i + half); ++j)
      s += width[j], ++cnt;
    smooth[i] = s / cnt;
  }
  const int palm_from = static_cast<int>(0.35 * bins);
  const int palm_bin =
      static_cast<int>(std::max_element(smooth.begin() + palm_from, smooth.end()) - smooth.begin());
  const double palm_width = smooth[palm_bin];
  double wrist_u = umin - 1.0;
  if (f.forearm_at_border && palm_bin > 2) {
    // Slabs that still hold the image edge are cut short by it (a tilted forearm): the wrist lies
    // beyond them.
    int margin = std::max(2, half);
    {
      const auto [a, b] = runs[arm_run];
      for (int k = a;; k = (k + 1) % n) {
        const int bin = static_cast<int>(dot(cv::Point2f(contour[k]) - c0, e1) - umin);
        margin = std::max(margin, bin + half + 1);
        if (k == b) break;
      }
    }
    double best = palm_width;
    for (int i = margin; i < palm_bin; ++i) best = std::min(best, smooth[i]);
    // The wrist is the distal end of the narrowest stretch (a forearm of even width is narrow all
    // along); a narrowing with more object beyond it (towards the arm end) is a wrist.
    int wrist_bin = -1;
    for (int i = margin; i < palm_bin; ++i)
      if (smooth[i] <= 1.03 * best) wrist_bin = i;
    if (wrist_bin > margin && best < options.wrist_width_ratio * palm_width) {
      wrist_u = umin + wrist_bin;
      f.wrist_cut = true;
    }
  }

  f.hand_mask = mask.clone();
  if (f.wrist_cut) {
    // Clear everything on the forearm side of the line u = wrist_u.
    for (int y = box.y; y < box.y + box.height; ++y) {
      auto* row = f.hand_mask.ptr<unsigned char>(y);
      for (int x = box.x; x < box.x + box.width; ++x)
        if (row[x] &&
            dot(cv::Point2f(static_cast<float>(x), static_cast<float>(y)) - c0, e1) < wrist_u)
          row[x] = 0;
    }
    // Ends of the wrist line: extreme hand pixels on it.
    float vmin = 1e9f, vmax = -1e9f;
    for (const auto& p : contour) {
      const cv::Point2f q = cv::Point2f(p) - c0;
      if (std::abs(dot(q, e1) - wrist_u) < 1.5f) {
        vmin = std::min(vmin, dot(q, e2));
        vmax = std::max(vmax, dot(q, e2));
      }
    }
    if (vmin <= vmax) {
      f.wrist_a = c0 + wrist_u * e1 + vmin * e2;
      f.wrist_b = c0 + wrist_u * e1 + vmax * e2;
    }
  }

  // Without a wrist cut the hand is the whole mask, whose axes are known.
  cv::Point2f c1 = c0, a1 = mask_main;
  f.sd_main = sd1, f.sd_minor = sd2;
  if (f.wrist_cut) {
    cv::Point2f a2;
    if (!principalAxes(f.hand_mask, c1, a1, a2, f.sd_main, f.sd_minor)) {
      f.reason = Reason::NoForeground;
      return f;
    }
  }
  if (dot(a1, e1) < 0) a1 = -a1;
  f.centre = c1;
  f.axis_main = a1;
  f.axis_minor = {-a1.y, a1.x};

  // Palm: the largest inscribed circle of the hand. The image edge counts as a boundary only where
  // the hand (not the forearm) touches it, which the caller reports separately.
  const cv::Rect roi = box;
  cv::Mat padded;
  cv::copyMakeBorder(f.hand_mask(roi), padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  cv::Mat dist;
  cv::distanceTransform(padded, dist, cv::DIST_L2, cv::DIST_MASK_5);
  // The first maximum in raster order, as cv::minMaxLoc finds it (without its call per row).
  float maxv = dist.at<float>(1, 1);
  cv::Point maxp(0, 0);
  for (int y = 0; y < roi.height; ++y) {
    const float* row = dist.ptr<float>(y + 1) + 1;
    for (int x = 0; x < roi.width; ++x)
      if (row[x] > maxv) maxv = row[x], maxp = {x, y};
  }
  f.palm_centre = cv::Point2f(maxp + roi.tl());
  f.palm_radius = maxv;
  if (f.palm_radius < 2.0) {
    f.reason = Reason::HandTooSmall;
    return f;
  }

  // Contour points the fingertip search must ignore: the image edge and the forearm.
  f.excluded.assign(static_cast<std::size_t>(n), 0);
  const double forearm_limit = f.wrist_cut ? wrist_u + 0.25 * f.palm_radius : -1e9;
  for (int i = 0; i < n; ++i) {
    const cv::Point2f p(contour[i]);
    if (onBorder(contour[i], w, h) || dot(p - c0, e1) < forearm_limit) f.excluded[i] = 1;
  }
  // The hand leaves the image where an edge contact lies well on the finger side of the palm.
  const float palm_u = dot(f.palm_centre - c0, e1);
  for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
    if (r == arm_run && f.forearm_at_border) continue;
    const auto [a, b] = runs[r];
    const cv::Point2f mid = 0.5f * (cv::Point2f(contour[a]) + cv::Point2f(contour[b]));
    if (dot(mid - c0, e1) > palm_u) f.hand_touches_border = true;
  }
  f.valid = true;
  return f;
}

}  // namespace fj::core
