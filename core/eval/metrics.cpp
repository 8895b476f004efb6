#include "eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace fj::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::array<PointSlot, kPointSlotCount> makeSlots() {
  std::array<PointSlot, kPointSlotCount> s{};
  int i = 0;
  auto joint = [&](Finger f, JointKind k, std::string_view name, std::string_view kind) {
    s[i++] = PointSlot{false, f, k, Gap::ThumbIndex, name, kind};
  };
  joint(Finger::Thumb, JointKind::Mcp, "thumb_mcp", "mcp");
  joint(Finger::Index, JointKind::Mcp, "index_mcp", "mcp");
  joint(Finger::Middle, JointKind::Mcp, "middle_mcp", "mcp");
  joint(Finger::Ring, JointKind::Mcp, "ring_mcp", "mcp");
  joint(Finger::Little, JointKind::Mcp, "little_mcp", "mcp");
  joint(Finger::Thumb, JointKind::Pip, "thumb_ip", "pip");
  joint(Finger::Index, JointKind::Pip, "index_pip", "pip");
  joint(Finger::Middle, JointKind::Pip, "middle_pip", "pip");
  joint(Finger::Ring, JointKind::Pip, "ring_pip", "pip");
  joint(Finger::Little, JointKind::Pip, "little_pip", "pip");
  joint(Finger::Index, JointKind::Dip, "index_dip", "dip");
  joint(Finger::Middle, JointKind::Dip, "middle_dip", "dip");
  joint(Finger::Ring, JointKind::Dip, "ring_dip", "dip");
  joint(Finger::Little, JointKind::Dip, "little_dip", "dip");
  joint(Finger::Thumb, JointKind::Tip, "thumb_tip", "tip");
  joint(Finger::Index, JointKind::Tip, "index_tip", "tip");
  joint(Finger::Middle, JointKind::Tip, "middle_tip", "tip");
  joint(Finger::Ring, JointKind::Tip, "ring_tip", "tip");
  joint(Finger::Little, JointKind::Tip, "little_tip", "tip");
  auto gap = [&](Gap g, std::string_view name) {
    s[i++] = PointSlot{true, Finger::Thumb, JointKind::Tip, g, name, "gap"};
  };
  gap(Gap::ThumbIndex, "gap_thumb_index");
  gap(Gap::IndexMiddle, "gap_index_middle");
  gap(Gap::MiddleRing, "gap_middle_ring");
  gap(Gap::RingLittle, "gap_ring_little");
  return s;
}

std::vector<double> finiteAbs(const std::vector<double>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) out.push_back(std::abs(v));
  return out;
}

std::vector<double> finite(const std::vector<double>& values) {
  std::vector<double> out;
  out.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) out.push_back(v);
  return out;
}

}  // namespace

const std::array<PointSlot, kPointSlotCount>& pointSlots() {
  static const std::array<PointSlot, kPointSlotCount> slots = makeSlots();
  return slots;
}

std::optional<int> pointSlotIndex(std::string_view name) {
  const auto& s = pointSlots();
  for (int i = 0; i < kPointSlotCount; ++i)
    if (s[i].name == name) return i;
  return std::nullopt;
}

const std::array<std::string_view, 5>& pointKinds() {
  static const std::array<std::string_view, 5> kinds = {"mcp", "pip", "dip", "tip", "gap"};
  return kinds;
}

PointError pointError(cv::Point2d detected, cv::Point2d truth, cv::Point2d direction,
                      double finger_width_px) {
  double len = std::hypot(direction.x, direction.y);
  if (!(len > 0.0)) {
    direction = {0.0, -1.0};
    len = 1.0;
  }
  const cv::Point2d u = direction / len;
  const cv::Point2d n(-u.y, u.x);
  const cv::Point2d e = detected - truth;
  PointError out;
  out.d_px = std::hypot(e.x, e.y);
  out.w_px = e.dot(u);
  out.h_px = e.dot(n);
  const double fw = finger_width_px > 0.0 ? finger_width_px : kNaN;
  out.d_fw = out.d_px / fw;
  out.w_fw = out.w_px / fw;
  out.h_fw = out.h_px / fw;
  return out;
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  const double t = pos - static_cast<double>(lo);
  return values[lo] + t * (values[hi] - values[lo]);
}

MeanSd meanSd(const std::vector<double>& values) {
  MeanSd out;
  out.n = static_cast<int>(values.size());
  if (values.empty()) {
    out.mean = out.sd = kNaN;
    return out;
  }
  double sum = 0.0;
  for (double v : values) sum += v;
  out.mean = sum / out.n;
  if (out.n >= 2) {
    double ss = 0.0;
    for (double v : values) ss += (v - out.mean) * (v - out.mean);
    out.sd = std::sqrt(ss / (out.n - 1));
  }
  return out;
}

std::vector<double> absBinShares(const std::vector<double>& values,
                                 const std::vector<double>& edges) {
  std::vector<double> shares(edges.size(), 0.0);
  if (values.empty() || edges.size() < 2) return shares;
  for (double v : values) {
    const double a = std::abs(v);
    std::size_t bin = edges.size() - 1;  // beyond the last edge
    for (std::size_t i = 1; i < edges.size(); ++i)
      if (a <= edges[i]) {
        bin = i - 1;
        break;
      }
    shares[bin] += 1.0;
  }
  for (double& s : shares) s /= static_cast<double>(values.size());
  return shares;
}

const std::vector<double>& pxBinEdges() {
  static const std::vector<double> e = {0, 5, 10, 15, 20, 25, 30};
  return e;
}

const std::vector<double>& fwBinEdges() {
  static const std::vector<double> e = {0, 0.1, 0.2, 0.3, 0.4, 0.5};
  return e;
}

std::vector<std::string> binLabels(const std::vector<double>& edges,
                                   const std::string& unit_suffix) {
  auto fmt = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  std::vector<std::string> out;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    out.push_back(fmt(edges[i]) + "-" + fmt(edges[i + 1]) + unit_suffix);
  if (!edges.empty()) out.push_back("gt" + fmt(edges.back()) + unit_suffix);
  return out;
}

SignedHistogram signedHistogram(const std::vector<double>& values, double limit, double step) {
  SignedHistogram h;
  h.limit = limit;
  h.step = step;
  const int bins = std::max(2, static_cast<int>(std::lround(2.0 * limit / step)));
  h.shares.assign(bins, 0.0);
  const std::vector<double> v = finite(values);
  h.n = static_cast<int>(v.size());
  if (v.empty()) return h;
  for (double x : v) {
    if (std::abs(x) > limit) {
      h.failure += 1.0;
      continue;
    }
    const int b = std::clamp(static_cast<int>(std::floor((x + limit) / step)), 0, bins - 1);
    h.shares[b] += 1.0;
  }
  for (double& s : h.shares) s /= h.n;
  h.failure /= h.n;
  return h;
}

std::vector<cv::Point2d> cumulativeCurve(const std::vector<double>& values, double max,
                                         double step) {
  std::vector<double> a = finiteAbs(values);
  std::sort(a.begin(), a.end());
  std::vector<cv::Point2d> out;
  const int steps = static_cast<int>(std::lround(max / step));
  for (int i = 0; i <= steps; ++i) {
    const double x = i * step;
    const auto within = std::upper_bound(a.begin(), a.end(), x + 1e-12) - a.begin();
    out.emplace_back(x,
                     a.empty() ? 0.0 : static_cast<double>(within) / static_cast<double>(a.size()));
  }
  return out;
}

double shareWithin(const std::vector<double>& values, double limit) {
  const std::vector<double> a = finiteAbs(values);
  if (a.empty()) return kNaN;
  const auto n = std::count_if(a.begin(), a.end(), [&](double v) { return v <= limit; });
  return static_cast<double>(n) / static_cast<double>(a.size());
}

ErrorStats errorStats(const std::vector<double>& px_in, const std::vector<double>& fw_in) {
  ErrorStats s;
  const std::vector<double> px = finite(px_in), fw = finite(fw_in);
  s.n = static_cast<int>(px.size());
  s.px = meanSd(px);
  s.fw = meanSd(fw);
  const std::vector<double> apx = finiteAbs(px), afw = finiteAbs(fw);
  s.median_abs_px = percentile(apx, 0.5);
  s.p90_abs_px = percentile(apx, 0.9);
  s.max_abs_px = apx.empty() ? kNaN : *std::max_element(apx.begin(), apx.end());
  s.median_abs_fw = percentile(afw, 0.5);
  s.p90_abs_fw = percentile(afw, 0.9);
  s.max_abs_fw = afw.empty() ? kNaN : *std::max_element(afw.begin(), afw.end());
  s.bins_px = absBinShares(px, pxBinEdges());
  s.bins_fw = absBinShares(fw, fwBinEdges());
  s.within_30px = shareWithin(px, 30.0);
  s.within_0_25fw = shareWithin(fw, 0.25);
  s.within_0_5fw = shareWithin(fw, 0.5);
  return s;
}

int matchPointsToBoxes(const std::vector<cv::Point2d>& points,
                       const std::vector<cv::Rect2d>& boxes) {
  auto inside = [](const cv::Point2d& p, const cv::Rect2d& b) {
    return p.x >= b.x && p.x <= b.x + b.width && p.y >= b.y && p.y <= b.y + b.height;
  };
  // Kuhn's augmenting paths: tiny sets (five tips, five boxes).
  std::vector<int> box_owner(boxes.size(), -1);
  int matched = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    std::vector<char> seen(boxes.size(), 0);
    std::function<bool(std::size_t)> place = [&](std::size_t q) {
      for (std::size_t b = 0; b < boxes.size(); ++b) {
        if (seen[b] || !inside(points[q], boxes[b])) continue;
        seen[b] = 1;
        if (box_owner[b] < 0 || place(static_cast<std::size_t>(box_owner[b]))) {
          box_owner[b] = static_cast<int>(q);
          return true;
        }
      }
      return false;
    };
    if (place(p)) ++matched;
  }
  return matched;
}

Jitter jitter(const std::vector<std::optional<cv::Point2d>>& positions) {
  Jitter j;
  std::vector<cv::Point2d> pts;
  for (const auto& p : positions)
    if (p) pts.push_back(*p);
  j.frames = static_cast<int>(pts.size());
  if (pts.empty()) {
    j.sd_px = j.sd_x_px = j.sd_y_px = j.max_step_px = kNaN;
    return j;
  }
  cv::Point2d sum(0, 0);
  for (const auto& p : pts) sum += p;
  j.mean = sum / static_cast<double>(pts.size());
  if (pts.size() >= 2) {
    double sx = 0, sy = 0;
    for (const auto& p : pts) {
      sx += (p.x - j.mean.x) * (p.x - j.mean.x);
      sy += (p.y - j.mean.y) * (p.y - j.mean.y);
    }
    const double n1 = static_cast<double>(pts.size() - 1);
    j.sd_x_px = std::sqrt(sx / n1);
    j.sd_y_px = std::sqrt(sy / n1);
    j.sd_px = std::sqrt((sx + sy) / n1);
  }
  for (std::size_t i = 1; i < positions.size(); ++i)
    if (positions[i] && positions[i - 1]) {
      const cv::Point2d d = *positions[i] - *positions[i - 1];
      j.max_step_px = std::max(j.max_step_px, std::hypot(d.x, d.y));
      ++j.steps;
    }
  if (j.steps == 0) j.max_step_px = kNaN;
  return j;
}

}  // namespace fj::core
