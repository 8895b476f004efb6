#include "detector/joints.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "detector/geometry_util.h"

namespace fj::core {
namespace {

// The edge of one side of a finger: contour points from the tip towards `stop` (exclusive of the
// forearm and the image edge), then the traced split line when the neighbour touches.
std::vector<cv::Point2f> sidePolyline(const TipsGaps& tg, int from, int step, int stop,
                                      const std::vector<cv::Point2f>* split, double max_len) {
  std::vector<cv::Point2f> out;
  const int n = static_cast<int>(tg.contour.size());
  double len = 0.0;
  for (int k = from; k >= 0 && k < n; k += step) {
    if (tg.excluded[k]) break;
    if (!out.empty()) len += cv::norm(tg.contour[k] - out.back());
    out.push_back(tg.contour[k]);
    if (k == stop || len > max_len) break;
  }
  if (split && split->size() > 1) out.insert(out.end(), split->begin() + 1, split->end());
  return out;
}

// First point of `line` whose projection on `dir` from `origin` reaches `level`, interpolated.
bool pointAtLevel(const std::vector<cv::Point2f>& line, cv::Point2f origin, cv::Point2f dir,
                  float level, cv::Point2f& out) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    const float a = dot(line[i - 1] - origin, dir), b = dot(line[i] - origin, dir);
    if ((a - level) * (b - level) <= 0.f && a != b) {
      const float t = (level - a) / (b - a);
      out = line[i - 1] + t * (line[i] - line[i - 1]);
      return true;
    }
  }
  return false;
}

struct Axis {
  cv::Point2f point;  // a point on the centre line
  cv::Point2f dir;    // unit, from the tip towards the base
  int sections = 0;   // matched cross-sections used
};

// Centre line from the midpoints of cross-sections matched at the same level on both edges.
Axis centreLine(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b,
                cv::Point2f tip, cv::Point2f dir0, float from, float to, float step) {
  std::vector<cv::Point2f> mids;
  for (float h = from; h <= to; h += step) {
    cv::Point2f pa, pb;
    if (pointAtLevel(a, tip, dir0, h, pa) && pointAtLevel(b, tip, dir0, h, pb))
      mids.push_back(0.5f * (pa + pb));
  }
  Axis ax{tip, dir0, static_cast<int>(mids.size())};
  if (mids.size() < 2) return ax;
  cv::Point2f m(0.f, 0.f);
  for (const auto& p : mids) m += p;
  m *= 1.f / static_cast<float>(mids.size());
  double sxx = 0, sxy = 0, syy = 0;
  for (const auto& p : mids) {
    const cv::Point2f q = p - m;
    sxx += q.x * q.x, sxy += q.x * q.y, syy += q.y * q.y;
  }
  const double theta = 0.5 * std::atan2(2 * sxy, sxx - syy);
  cv::Point2f d(static_cast<float>(std::cos(theta)), static_cast<float>(std::sin(theta)));
  if (dot(d, dir0) < 0) d = -d;
  // With only a short stretch of edge the fit is noisy: do not let it turn far from the prior.
  if (dot(d, dir0) < std::cos(25.0 * CV_PI / 180.0)) d = dir0;
  ax.point = m;
  ax.dir = d;
  return ax;
}

// The finger's distal end on its centre line: the contour point near the tip candidate closest to
// the line, preferring the most distal.
cv::Point2f tipOnAxis(const TipsGaps& tg, int tip_at, const Axis& ax, int window) {
  const int n = static_cast<int>(tg.contour.size());
  cv::Point2f best = tg.contour[tip_at];
  float best_score = 1e9f;
  for (int k = std::max(0, tip_at - window); k <= std::min(n - 1, tip_at + window); ++k) {
    const cv::Point2f q = tg.contour[k] - ax.point;
    const float off = std::abs(cross(q, ax.dir));
    const float score = off + 0.05f * dot(q, ax.dir);
    if (score < best_score) best_score = score, best = tg.contour[k];
  }
  return best;
}

// Width across the finger at `level` from the tip, in px. The edges are contour pixel centres, half
// a pixel inside the true boundary on each side, hence the extra pixel. Where only one edge reaches
// that level (a touching neighbour whose valley was not traced so far), twice the half-width from
// the centre line to the free edge. 0 when neither edge reaches it.
float widthAt(const std::vector<cv::Point2f>& a, const std::vector<cv::Point2f>& b, cv::Point2f tip,
              cv::Point2f dir, float level) {
  cv::Point2f pa, pb;
  const bool ha = pointAtLevel(a, tip, dir, level, pa), hb = pointAtLevel(b, tip, dir, level, pb);
  const cv::Point2f q = perp(dir), centre = tip + level * dir;
  if (ha && hb) return std::abs(dot(pb - pa, q)) + 1.f;
  if (ha) return 2.f * std::abs(dot(pa - centre, q)) + 1.f;
  if (hb) return 2.f * std::abs(dot(pb - centre, q)) + 1.f;
  return 0.f;
}

Keypoint kp(cv::Point2f p, float c) {
  return {p, std::clamp(c, 0.f, 1.f), true};
}

// Mean grey level across the middle of the finger at distance s from the tip along `dir`.
float acrossMean(const cv::Mat& grey, cv::Point2f tip, cv::Point2f dir, float s, float half_width) {
  const cv::Point2f q = perp(dir), c = tip + s * dir;
  float sum = 0.f;
  int n = 0;
  for (float t = -half_width; t <= half_width; t += 1.f, ++n)
    sum += sampleBilinear(grey, c + t * q);
  return n ? sum / static_cast<float>(n) : 0.f;
}

// The PIP's dorsal skin creases: the darkest line across the finger near the expected distance.
// Returns the refined tip-to-PIP distance, or `prior` when no crease stands out.
float creaseRefine(const cv::Mat& grey, cv::Point2f tip, cv::Point2f dir, float prior, float fw,
                   float search) {
  if (search <= 0.f || grey.empty()) return prior;
  const float delta = std::max(1.5f, 0.12f * fw);
  const float lo = std::max(0.5f * prior, prior - search), hi = prior + search;
  const float step = 0.5f;
  const int n = static_cast<int>((hi - lo) / step) + 1;
  std::vector<float> c(static_cast<std::size_t>(n));
  const float hw = std::max(1.f, 0.3f * fw);
  for (int i = 0; i < n; ++i) {
    const float s = lo + step * static_cast<float>(i);
    c[i] = acrossMean(grey, tip, dir, s, hw) - 0.5f * (acrossMean(grey, tip, dir, s - delta, hw) +
                                                       acrossMean(grey, tip, dir, s + delta, hw));
  }
  // A knuckle has a band of creases: smooth over about a tenth of a finger width.
  const int r = std::max(1, static_cast<int>(0.1f * fw / step));
  float best = 1e9f, best_s = prior, best_c = 0.f;
  for (int i = 0; i < n; ++i) {
    float v = 0.f;
    int m = 0;
    for (int j = std::max(0, i - r); j <= std::min(n - 1, i + r); ++j, ++m) v += c[j];
    v /= static_cast<float>(m);
    const float s = lo + step * static_cast<float>(i);
    const float score = v + 4.f * std::abs(s - prior) / fw;  // grey levels per FW of displacement
    if (score < best) best = score, best_s = s, best_c = v;
  }
  return best_c < -2.f ? best_s : prior;
}

bool gapOpen(const TipsGaps& tg, int g) {
  return !tg.gap_extended[g];
}

}  // namespace

JointsResult placeJoints(const TipsGaps& tg, const HandFrame& frame, const cv::Mat& grey,
                         const JointOptions& options) {
  JointsResult out;
  const int s =
      tg.contour_reversed ? -1 : +1;  // contour step from a finger towards the little finger
  const float fw0 = static_cast<float>(tg.finger_width);
  std::array<std::vector<cv::Point2f>, kFingerCount> thumb_side, little_side;
  std::array<Axis, kFingerCount> axes{};
  std::array<cv::Point2f, kFingerCount> tips{}, bases{};
  std::array<float, kFingerCount> lengths{}, widths{};
  std::array<bool, kFingerCount> open{};

  // Long fingers: centre line and tip.
  for (int f = 1; f < kFingerCount; ++f) {
    const cv::Point2f tip0 = tg.tips[f];
    // Level of the finger's base: its gaps to the neighbouring long fingers.
    cv::Point2f base;
    if (f == 1)
      base = tg.gaps[1], open[f] = gapOpen(tg, 1);
    else if (f == 4)
      base = tg.gaps[3], open[f] = gapOpen(tg, 3);
    else
      base = 0.5f * (tg.gaps[f - 1] + tg.gaps[f]), open[f] = gapOpen(tg, f - 1) && gapOpen(tg, f);
    const cv::Point2f dir0 = normalized(base - tip0);
    const float len0 = std::max(1.f, dot(base - tip0, dir0));
    const auto* split_thumb = tg.gap_extended[f - 1] ? &tg.split[f - 1] : nullptr;
    const auto* split_little = (f < 4 && tg.gap_extended[f]) ? &tg.split[f] : nullptr;
    const double reach = std::max<double>(2.0 * len0, 4.0 * fw0);
    thumb_side[f] = sidePolyline(tg, tg.tip_at[f], -s, tg.gap_at[f - 1], split_thumb, reach);
    little_side[f] =
        sidePolyline(tg, tg.tip_at[f], s, f < 4 ? tg.gap_at[f] : -1, split_little, reach);
    axes[f] = centreLine(thumb_side[f], little_side[f], tip0, dir0, 0.3f * fw0, 3.0f * fw0,
                         std::max(1.f, 0.1f * fw0));
    const int window = std::max(2, static_cast<int>(0.5f * fw0));
    tips[f] = axes[f].sections >= 2 ? tipOnAxis(tg, tg.tip_at[f], axes[f], window) : tip0;
    bases[f] = base;
    lengths[f] = std::max(1.f, dot(base - tips[f], axes[f].dir));
  }

  // PIPs and the finger width, twice: the width is measured across the PIP, and the PIP's expected
  // place is given in finger widths.
  std::array<float, kFingerCount> pip_dist{};
  float fw = fw0;
  for (int iter = 0; iter < 2; ++iter) {
    for (int f = 1; f < kFingerCount; ++f) {
      const int li = f - 1;
      float prior = static_cast<float>(options.pip_fw[li]) * fw;
      if (open[f]) prior = 0.5f * (prior + static_cast<float>(options.pip_ratio[li]) * lengths[f]);
      pip_dist[f] = creaseRefine(grey, tips[f], axes[f].dir, prior, fw,
                                 static_cast<float>(options.crease_search_fw) * fw);
      widths[f] = widthAt(thumb_side[f], little_side[f], tips[f], axes[f].dir, pip_dist[f]);
    }
    // The unit is the middle finger's width; index and ring are about as wide, the little finger
    // is clearly narrower and not used.
    float next = widths[2];
    if (!(next > 0.5f * fw && next < 1.6f * fw)) {
      std::vector<float> ok;
      for (int f = 1; f < 4; ++f)
        if (widths[f] > 0.5f * fw && widths[f] < 1.6f * fw) ok.push_back(widths[f]);
      if (ok.empty()) {
        next = fw;
      } else {
        std::sort(ok.begin(), ok.end());
        next = ok[ok.size() / 2];
      }
    }
    fw = next;
  }
  out.finger_width = fw;

  for (int f = 1; f < kFingerCount; ++f) {
    const int li = f - 1;
    const cv::Point2f d = axes[f].dir, tip = tips[f];
    const float dp = pip_dist[f];
    float dm = dp * (1.f + static_cast<float>(options.mcp_of_pip[li]));
    if (open[f]) dm = 0.5f * (dm + lengths[f] + static_cast<float>(options.mcp_gap_fw) * fw);
    FingerResult& fr = out.fingers[f];
    const float gap_conf =
        0.5f * (tg.gap_confidence[std::max(0, f - 1)] + tg.gap_confidence[std::min(3, f)]);
    const float conf = std::min(tg.tip_confidence[f], 0.5f + 0.5f * gap_conf) *
                       (axes[f].sections >= 3 ? 1.f : 0.7f);
    fr.tip = kp(tip, tg.tip_confidence[f]);
    fr.dip = kp(tip + static_cast<float>(options.dip_of_pip[li]) * dp * d, conf);
    fr.pip = kp(tip + dp * d, conf);
    fr.mcp = kp(tip + dm * d, 0.8f * conf);
    fr.base = tip + lengths[f] * d;
    fr.direction = -d;
    fr.length_px = lengths[f];
    fr.width_px = widths[f];
  }

  // Thumb: follow its centre line from the tip by maximising the distance to the hand edge across
  // the line, starting along the midline of its two edges.
  {
    FingerResult& fr = out.fingers[0];
    const cv::Point2f tip0 = tg.tips[0];
    const auto index_side = sidePolyline(tg, tg.tip_at[0], s, tg.gap_at[0], nullptr, 4.0 * fw);
    const auto outer_side = sidePolyline(tg, tg.tip_at[0], -s, -1, nullptr, 4.0 * fw);
    const cv::Point2f dir0 = normalized(frame.palm_centre - tip0);
    const Axis ax = centreLine(index_side, outer_side, tip0, dir0, 0.5f * fw, 1.6f * fw, 1.f);
    const cv::Point2f tip =
        ax.sections >= 2 ? tipOnAxis(tg, tg.tip_at[0], ax, std::max(2, static_cast<int>(0.5f * fw)))
                         : tip0;
    std::vector<cv::Point2f> line{tip};
    cv::Point2f p = tip, d = ax.dir;
    const float total = static_cast<float>(options.thumb_mcp_fw) * fw * 1.05f;
    const int search = std::max(1, static_cast<int>(std::lround(0.3f * fw)));
    float len = 0.f;
    // Beyond the thumb-index web the ridge runs into the palm: from there keep the direction.
    const float web_level = dot(tg.gaps[0] - tip, ax.dir);
    while (len < total) {
      const cv::Point2f q = perp(d);
      cv::Point2f next = p + d;
      if (dot(next - tip, ax.dir) < web_level) {
        float best = -1.f;
        cv::Point2f best_p = next;
        for (int j = -search; j <= search; ++j) {
          const cv::Point2f c = p + d + static_cast<float>(j) * 0.5f * q;
          const float v =
              sampleBilinear(frame.distance, c) - 0.02f * std::abs(static_cast<float>(j));
          if (v > best) best = v, best_p = c;
        }
        next = best_p;
        d = normalized(0.85f * d + 0.15f * normalized(next - p));
        next = p + d;
      }
      len += 1.f;
      p = next;
      line.push_back(p);
    }
    auto along = [&](float a) {
      float acc = 0.f;
      for (std::size_t i = 1; i < line.size(); ++i) {
        const float seg = static_cast<float>(cv::norm(line[i] - line[i - 1]));
        if (acc + seg >= a)
          return line[i - 1] + ((a - acc) / std::max(seg, 1e-6f)) * (line[i] - line[i - 1]);
        acc += seg;
      }
      return line.back();
    };
    const float conf = std::min(tg.tip_confidence[0], static_cast<float>(tg.thumb_confidence));
    fr.tip = kp(tip, tg.tip_confidence[0]);
    fr.pip = kp(along(static_cast<float>(options.thumb_ip_fw) * fw), conf);
    fr.mcp = kp(along(static_cast<float>(options.thumb_mcp_fw) * fw), 0.7f * conf);
    fr.dip = Keypoint{};
    fr.base = fr.mcp.pos;
    fr.direction = normalized(tip - fr.mcp.pos);
    fr.length_px = static_cast<float>(options.thumb_mcp_fw) * fw;
    fr.width_px =
        widthAt(index_side, outer_side, tip, ax.dir, static_cast<float>(options.thumb_ip_fw) * fw);
    fr.centre_line = std::move(line);
  }
  return out;
}

}  // namespace fj::core
