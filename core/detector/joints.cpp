#include "detector/joints.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "detector/finger_band.h"
#include "detector/geometry_util.h"

namespace fj::core {
namespace {

struct Axis {
  cv::Point2f point;  // a point on the centre line
  cv::Point2f dir;    // unit, from the tip towards the base
  int sections = 0;   // matched cross-sections used
};

bool segmentsCross(cv::Point2f a, cv::Point2f b, cv::Point2f c, cv::Point2f d) {
  const float d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const float d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

Keypoint kp(cv::Point2f p, float c) {
  return {p, std::clamp(c, 0.f, 1.f), true};
}

// Evidence of a knuckle's dorsal skin creases along a finger's centre line. The grey level
// averaged across the middle of the finger shows each knuckle as a band of thin dark creases on a
// broader darker patch of wrinkled skin: E(s) is the darkness at distance s from the tip against
// the darker of its two neighbours at both scales (0.12 and 0.35 finger widths), in units of its
// own robust spread along the finger, or of a noise floor where that spread is smaller. A crease is
// darker than the skin on both sides; against the neighbours' mean, a step (the edge of a bright
// nail, a shadow's border) would count as half a crease of its height, and on the generated hands
// such a nail edge drew the DIP term (and the PIP with it) towards the tip.
struct CreaseProfile {
  static constexpr float step = 1.f;  // px between levels
  float from = 0.f;
  std::vector<float> e;  // normalised evidence per level
  float at(float dist) const {
    const float x = (dist - from) / step;
    // floor(x) + 1 is an index of e exactly when 0 <= x < size - 1 (there floor is truncation).
    if (!(x >= 0.f && x < static_cast<float>(static_cast<int>(e.size())) - 1.f)) return 0.f;
    const int i = static_cast<int>(x);
    const float f = x - static_cast<float>(i);
    return (1.f - f) * e[i] + f * e[i + 1];
  }
};

// Smallest spread of the crease evidence, grey levels (see creaseProfile). Creases on the real
// photos spread wider; sensor noise on a smooth finger stays below it.
constexpr float kCreaseNoiseFloor = 2.0f;

CreaseProfile creaseProfile(const cv::Mat& grey, cv::Point2f tip, cv::Point2f dir, float fw,
                            float to) {
  CreaseProfile p;
  p.from = std::max(1.f, 0.3f * fw);
  const int n = static_cast<int>((to - p.from) / p.step) + 1;
  if (grey.empty() || n < 8) return p;
  const cv::Point2f q = perp(dir);
  const float hw = std::max(1.f, 0.3f * fw);
  std::vector<float> m(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const cv::Point2f c = tip + (p.from + p.step * static_cast<float>(i)) * dir;
    float sum = 0.f;
    int cnt = 0;
    // Each coordinate of c + t q is monotonic in t: when both ends of [-hw, hw] are inside the
    // image, every sample is.
    if (bilinearInside(grey, c + (-hw) * q) && bilinearInside(grey, c + hw * q))
      for (float t = -hw; t <= hw; t += 1.f, ++cnt) sum += sampleBilinearInside(grey, c + t * q);
    else
      for (float t = -hw; t <= hw; t += 1.f, ++cnt) sum += sampleBilinear(grey, c + t * q);
    m[i] = sum / static_cast<float>(std::max(1, cnt));
  }
  const int d1 = std::max(1, static_cast<int>(std::lround(0.12f * fw / p.step)));
  const int d2 = std::max(2, static_cast<int>(std::lround(0.35f * fw / p.step)));
  const int sm = std::max(1, static_cast<int>(std::lround(0.08f * fw / p.step)));
  auto at = [&](int i) { return m[std::clamp(i, 0, n - 1)]; };
  std::vector<float> e(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    e[i] = std::min(at(i - d1), at(i + d1)) - at(i) + std::min(at(i - d2), at(i + d2)) - at(i);
  p.e.resize(e.size());
  for (int i = 0; i < n; ++i) {
    float v = 0.f;
    int cnt = 0;
    for (int j = std::max(0, i - sm); j <= std::min(n - 1, i + sm); ++j, ++cnt) v += e[j];
    p.e[i] = v / static_cast<float>(cnt);
  }
  std::vector<float> sorted = p.e;
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  const float med = sorted[n / 2];
  for (auto& v : sorted) v = std::abs(v - med);
  std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
  // The spread has a floor: on a finger without visible creases (a smooth or blurred image) the
  // profile is sensor noise alone, and normalised by its own spread that noise would pull the
  // joints about from frame to frame. Real creases are several grey levels deep.
  const float sigma = std::max(1.4826f * sorted[n / 2], kCreaseNoiseFloor);
  for (auto& v : p.e) v = (v - med) / sigma;
  return p;
}

// The PIP (or the thumb's IP) on the creases: maximises E(s) + E(dip_ratio s) / 2 (the DIP's
// creases lie at a fixed fraction of the tip-to-PIP distance; 0 = no such term) minus the log of a
// Gaussian prior around `prior` with a spread of `prior_sd`, over [lo, hi]. Returns the distance
// from the tip, px, and its score.
std::pair<float, float> pipOnCreases(const CreaseProfile& p, float prior, float prior_sd,
                                     float dip_ratio, float lo, float hi) {
  float best = -1e9f, best_s = prior;
  for (float sv = lo; sv <= hi; sv += 0.5f) {
    const float z = (sv - prior) / prior_sd;
    const float score =
        p.at(sv) + (dip_ratio > 0.f ? 0.5f * p.at(dip_ratio * sv) : 0.f) - 0.5f * z * z;
    if (score > best) best = score, best_s = sv;
  }
  return {best_s, best};
}

// The first outline point, walking from contour index `from` in direction `step`, at least
// `distance` px from where the walk began (the last point before the forearm or the image edge).
cv::Point2f outlineAtDistance(const TipsGaps& tg, int from, int step, double distance) {
  const int n = static_cast<int>(tg.contour.size());
  const cv::Point2f start = tg.contour[from];
  cv::Point2f last = start;
  for (int k = from; k >= 0 && k < n && !tg.excluded[k]; k += step) {
    last = tg.contour[k];
    if (cv::norm(last - start) >= distance) break;
  }
  return last;
}

// Width across the PIP of the index, middle, ring and little finger relative to the middle
// finger's: medians over the person-made 11k labels in ../shared/data (traced band widths at the
// labelled PIPs).
constexpr std::array<float, 4> kWidthOfMiddle = {0.96f, 1.f, 0.93f, 0.82f};
// The thumb is about this much wider than the middle finger (Buryanov & Kotiuk 2010: breadth at
// the IP about 20 mm against 17 mm at the middle finger's PIP).
constexpr float kThumbWidthOfMiddle = 1.15f;

// The PIP's nearest and furthest places along a finger with open webs, as fractions of its
// tip-to-web length: outside the range of the person-made 11k labels (tip to PIP over tip to the
// deeper labelled web beside the finger: 0.58-0.76 index, 0.53-0.72 middle, 0.54-0.73 ring,
// 0.62-0.83 little).
constexpr float kPipMinOfLength = 0.45f;
constexpr float kPipMaxOfLength = 0.9f;
// A finger band this many times wider than its neighbours' holds two fingers.
constexpr float kMergedBandWidth = 1.4f;

bool gapOpen(const TipsGaps& tg, int g) {
  return !tg.gap_extended[g];
}

}  // namespace

float handFingerWidth(const std::array<float, kFingerCount>& widths, float fw) {
  // FW is the middle finger's width across its PIP; failing that, the others' scaled to it. A
  // middle band much wider than its neighbours' (scaled) spans two fingers: pressed against
  // the ring or index finger without a visible crease between them. Beyond the geometric mean
  // of one and two finger widths (1.4) the lower median of the neighbours gives the width.
  float next = widths[2];
  std::vector<float> others;
  for (int f : {1, 3, 4})
    if (widths[f] > 0.f) others.push_back(widths[f] / kWidthOfMiddle[f - 1]);
  if (others.size() >= 2) {
    std::sort(others.begin(), others.end());
    const float lower_median = others[(others.size() - 1) / 2];
    if (next > kMergedBandWidth * lower_median) next = lower_median;
  }
  if (!(next > 0.5f * fw && next < 1.6f * fw)) {
    std::vector<float> ok;
    for (int f = 1; f < kFingerCount; ++f) {
      const float w = widths[f] / kWidthOfMiddle[f - 1];
      if (w > 0.5f * fw && w < 1.6f * fw) ok.push_back(w);
    }
    if (ok.empty()) {
      next = fw;
    } else {
      std::sort(ok.begin(), ok.end());
      next = ok[ok.size() / 2];
    }
  }
  return next;
}

JointsResult placeJoints(const TipsGaps& tg, const HandFrame& frame, const cv::Mat& grey,
                         const JointOptions& options) {
  JointsResult out;
  const int s =
      tg.contour_reversed ? -1 : +1;  // contour step from a finger towards the little finger
  const float fw0 = static_cast<float>(tg.finger_width);
  std::array<FingerBand, kFingerCount> bands;
  std::array<float, kFingerCount> band_shift{};  // level of the tip in its band's frame, px
  std::array<Axis, kFingerCount> axes{};
  std::array<cv::Point2f, kFingerCount> tips{}, bases{};
  std::array<float, kFingerCount> lengths{}, widths{};
  std::array<bool, kFingerCount> open{};

  // Long fingers: centre line and tip.
  for (int f = 1; f < kFingerCount; ++f) {
    const cv::Point2f tip0 = tg.tips[f];
    // Level of the finger's base: its gaps to the neighbouring long fingers.
    // The index and little finger have a gap on one side only: the other end of their base is the
    // outline on the free side as far from the tip as the gap is.
    cv::Point2f base;
    if (f == 1)
      base = 0.5f *
             (tg.gaps[1] + outlineAtDistance(tg, tg.tip_at[1], -s, cv::norm(tg.gaps[1] - tip0))),
      open[f] = gapOpen(tg, 1);
    else if (f == 4)
      base =
          0.5f * (tg.gaps[3] + outlineAtDistance(tg, tg.tip_at[4], s, cv::norm(tg.gaps[3] - tip0))),
      open[f] = gapOpen(tg, 3);
    else
      base = 0.5f * (tg.gaps[f - 1] + tg.gaps[f]), open[f] = gapOpen(tg, f - 1) && gapOpen(tg, f);
    // Towards the base when both gaps are open (their webs are found reliably); along the hand's
    // main axis when the finger touches a neighbour (closed fingers lie nearly parallel to it, and
    // a traced valley can end on the wrong crease).
    const bool touching = tg.gap_extended[f - 1] || (f < 4 && tg.gap_extended[f]);
    const cv::Point2f dir0 = touching ? -frame.axis_main : normalized(base - tip0);
    const float len0 = std::max(1.f, dot(base - tip0, dir0));
    bases[f] = base;
    // The finger's band: both boundaries (outline or crease to the neighbour) followed from the
    // tip towards the palm give its axis and its width profile.
    // Where the finger touches a neighbour its notch lies near the tips and says nothing about its
    // length: fit the axis over a typical finger's length instead.
    if (touching) {
      // Which way the finger points is uncertain: try the hand's axis, turned either way, the
      // direction of the palm centre and of the gaps; keep the best-supported band.
      const cv::Point2f a = -frame.axis_main;
      const float r = static_cast<float>(10.0 * CV_PI / 180.0);
      const float c = std::cos(r), sn = std::sin(r);
      const std::vector<cv::Point2f> dirs = {a,
                                             {c * a.x - sn * a.y, sn * a.x + c * a.y},
                                             {c * a.x + sn * a.y, -sn * a.x + c * a.y},
                                             normalized(frame.palm_centre - tip0),
                                             normalized(base - tip0)};
      bands[f] =
          traceFingerBandFrom(grey, frame.hand_mask, tip0, dirs, fw0, std::max(len0, 3.5f * fw0));
    } else {
      bands[f] = traceFingerBand(grey, frame.hand_mask, tip0, dir0, fw0, len0);
    }
    const int window = std::max(2, static_cast<int>(0.8f * fw0));
    if (bands[f].valid) {
      axes[f] = {bands[f].tip, bands[f].dir, static_cast<int>(bands[f].s.size())};
      tips[f] = distalEndOnAxis(tg.contour, tg.tip_at[f], window, bands[f].tip, bands[f].dir,
                                0.35f * fw0);
      // The end on the axis must lie on the finger's cap, near the chosen tip.
      if (cv::norm(tips[f] - tip0) > 0.5f * fw0) tips[f] = tip0;
      band_shift[f] = dot(tips[f] - bands[f].tip, bands[f].dir);
    } else {
      axes[f] = {tip0, dir0, 0};
      tips[f] = tip0;
    }
    lengths[f] = std::max(1.f, dot(base - tips[f], axes[f].dir));
    if (bands[f].valid) {
      const FingerBand& b = bands[f];
      const cv::Point2f q = perp(b.dir);
      for (std::size_t i = 0; i < b.s.size(); ++i) {
        out.left_boundary[f].push_back(b.pointAt(b.s[i]) + b.left[i] * q);
        out.right_boundary[f].push_back(b.pointAt(b.s[i]) + b.right[i] * q);
      }
    }
  }

  // The webs between the long fingers: from the notch along the dark line between them (the
  // crease where they touch, the shadowed table where they part) to where it fades. The outline's
  // notch stops short of the web where the shadowed table between the fingers differs from the
  // table and so was taken for hand. The fingers' lengths are measured to the webs' level.
  out.gaps[0] = tg.gaps[0];
  for (int g = 1; g < kGapCount; ++g) {
    const cv::Point2f start = tg.contour[tg.gap_at[g]];
    const cv::Point2f u = normalized(axes[g].dir + axes[g + 1].dir);
    out.web_paths[g] =
        options.web_trace_fw > 0.0
            ? traceWeb(grey, start, u, fw0, static_cast<float>(options.web_trace_fw) * fw0)
            : std::vector<cv::Point2f>{start};
    out.gaps[g] = out.web_paths[g].back();
  }
  for (int f = 1; f < kFingerCount; ++f) {
    cv::Point2f base;
    if (f == 1)
      base = 0.5f * (out.gaps[1] +
                     outlineAtDistance(tg, tg.tip_at[1], -s, cv::norm(out.gaps[1] - tips[f])));
    else if (f == 4)
      base = 0.5f * (out.gaps[3] +
                     outlineAtDistance(tg, tg.tip_at[4], s, cv::norm(out.gaps[3] - tips[f])));
    else
      base = 0.5f * (out.gaps[f - 1] + out.gaps[f]);
    bases[f] = base;
    lengths[f] = std::max(1.f, dot(base - tips[f], axes[f].dir));
  }

  // PIPs and the finger width, twice: the width is measured across the PIP, and the PIP's expected
  // place is given in finger widths.
  std::array<float, kFingerCount> pip_dist{};
  float fw = fw0;
  const float sd = static_cast<float>(options.crease_search_fw);
  for (int iter = 0; iter < 2; ++iter) {
    // The four PIPs together: each finger's expected tip-to-PIP distance is scaled by one common
    // factor k for the hand (its own finger width and build), so that creases found clearly on
    // some fingers pull a finger without a clear crease (or with a stronger one elsewhere) to its
    // proportionate place. k has a prior spread of 0.12 (the finger width's error); each finger
    // keeps its own spread `sd` around k times its expectation.
    std::array<CreaseProfile, kFingerCount> prof;
    std::array<float, kFingerCount> prior{};
    // Where the webs beside the finger are open, the PIP lies well distal of their level and well
    // proximal of the tip, at a fairly constant fraction of the way: the dark line of a web (often
    // the strongest crease along the finger) or a deep DIP crease, with a first finger width that
    // came out short, must not draw the PIP onto it. A web nearer the tip than a typical PIP is no
    // web (a notch where touching fingers part) and bounds nothing.
    std::array<float, kFingerCount> bound_lo, bound_hi;
    bound_lo.fill(-std::numeric_limits<float>::infinity());
    bound_hi.fill(std::numeric_limits<float>::infinity());
    for (int f = 1; f < kFingerCount; ++f) {
      const int li = f - 1;
      prior[f] = static_cast<float>(options.pip_fw[li]) * fw;
      if (open[f])
        prior[f] = 0.5f * (prior[f] + static_cast<float>(options.pip_ratio[li]) * lengths[f]);
      if (sd > 0.f) prof[f] = creaseProfile(grey, tips[f], axes[f].dir, fw, 1.5f * prior[f] + fw);
      const float cap = kPipMaxOfLength * lengths[f];
      if (open[f] && cap >= static_cast<float>(options.pip_fw[li]) * fw)
        bound_lo[f] = kPipMinOfLength * lengths[f], bound_hi[f] = cap;
    }
    if (sd > 0.f) {
      float best_total = -1e9f;
      for (float k = 0.75f; k <= 1.35f; k += 0.01f) {
        float total = -0.5f * ((k - 1.f) / 0.12f) * ((k - 1.f) / 0.12f);
        std::array<float, kFingerCount> at{};
        for (int f = 1; f < kFingerCount; ++f) {
          const float c = k * prior[f];
          const float hi = std::min(c + 3.5f * sd * fw, bound_hi[f]);
          const float lo = std::max(c - 3.5f * sd * fw, bound_lo[f]);
          const auto [pos, score] =
              pipOnCreases(prof[f], c, sd * fw, static_cast<float>(options.dip_of_pip[f - 1]),
                           std::min(lo, hi), hi);
          at[f] = pos, total += score;
        }
        if (total > best_total) best_total = total, pip_dist = at;
      }
    } else {
      pip_dist = prior;
    }
    // A finger is widest at its PIP knuckle and narrows towards the tip. Where the PIP estimate
    // falls short (a low first width), the width measured there is low too and would hold the
    // estimate short; the widest section from the estimate to a fifth beyond it breaks that loop
    // and, with the PIP found, is its own width.
    for (int f = 1; f < kFingerCount; ++f) {
      widths[f] = 0.f;
      if (!bands[f].valid) continue;
      for (float m = 1.f; m <= 1.201f; m += 0.05f)
        widths[f] = std::max(widths[f], bands[f].widthAt(m * pip_dist[f] + band_shift[f]));
    }
    fw = handFingerWidth(widths, fw);
  }
  out.finger_width = fw;

  for (int f = 1; f < kFingerCount; ++f) {
    const int li = f - 1;
    const cv::Point2f d = axes[f].dir, tip = tips[f];
    const float dp = pip_dist[f];
    // The MCP continues the finger beyond the PIP by a fixed fraction of the tip-to-PIP distance
    // (the phalanges' proportions; in the labels this ratio varies by only 0.05, while the MCP's
    // distance beyond the gaps varies by 0.3 FW). Without a band the gaps' level is all there is.
    // Where the finger's webs are open, their level is a second, independent estimate: the two are
    // weighted (mcp_gap_weight) by about the inverse of their spreads (PIP-based: the ratio's
    // 0.12 FW plus twice the PIP's error; web-based: 0.3 FW in the labels plus the web's error).
    const float dm_pip = dp * (1.f + static_cast<float>(options.mcp_of_pip[li]));
    const float dm_web = lengths[f] + static_cast<float>(options.mcp_gap_fw) * fw;
    const float w_web = open[f] ? static_cast<float>(options.mcp_gap_weight) : 0.f;
    const float dm = bands[f].valid ? (1.f - w_web) * dm_pip + w_web * dm_web : dm_web;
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

  // Thumb: two bands, as the thumb bends at its IP joint (by up to about 25 degrees in the
  // labels). The distal band starts from the tip along the thumb's outer outline; the IP lies on
  // its creases near the expected distance; the proximal band continues from the IP and carries
  // the MCP.
  {
    FingerResult& fr = out.fingers[0];
    const cv::Point2f tip0 = tg.tips[0];
    const float tw = kThumbWidthOfMiddle * fw;
    // The thumb's direction from its outer side, the hand's free outline from 0.8 to 2.2 thumb
    // widths from the tip (about IP to MCP), which runs along the thumb's axis whatever its pose.
    // Not from the thumb-index notch: only on a widely abducted thumb is that notch its web at the
    // level of its base. On a thumb lying along the index (adducted, touching it) the notch is
    // where the cap parts from the index, beside the tip; on a half-abducted one the web lies
    // beside the proximal phalanx. Aiming at the midpoint between notch and opposite outline then
    // points across the thumb into the index, and the bands traced from there carry the thumb's
    // IP and MCP onto the index (the fingers_cross rejections on the 11k photos). The band is
    // fitted over the thumb's typical tip-to-MCP length, as the notch gives no length either.
    const cv::Point2f outer_a = outlineAtDistance(tg, tg.tip_at[0], -s, 0.8 * tw);
    const cv::Point2f outer_b = outlineAtDistance(tg, tg.tip_at[0], -s, 2.2 * tw);
    const cv::Point2f dir0 =
        cv::norm(outer_b - outer_a) > 0.5f * tw ? normalized(outer_b - outer_a) : -frame.axis_main;
    const float thumb_length = static_cast<float>(options.thumb_mcp_fw) * fw;
    FingerBandOptions distal;
    distal.from_fw = 0.5f, distal.to_fw = 2.0f, distal.fit_to_fw = 1.6f, distal.max_turn_deg = 25.f;
    const FingerBand bd =
        traceFingerBand(grey, frame.hand_mask, tip0, dir0, tw, thumb_length, distal);
    cv::Point2f tip = tip0, d = dir0;
    if (bd.valid) {
      d = bd.dir;
      // Seen from above, the thumb lies on its side and its cap is lopsided: its end is the
      // outline point furthest along the axis (annotators mark it there), not where the axis
      // crosses the outline.
      const int n = static_cast<int>(tg.contour.size());
      const int window = std::max(2, static_cast<int>(0.8f * tw));
      float best = 1e9f;
      for (int k = std::max(0, tg.tip_at[0] - window); k <= std::min(n - 1, tg.tip_at[0] + window);
           ++k) {
        const cv::Point2f v = tg.contour[k] - bd.tip;
        if (std::abs(cross(d, v)) > 0.6f * tw) continue;
        if (dot(v, d) < best) best = dot(v, d), tip = tg.contour[k];
      }
      if (cv::norm(tip - tip0) > 0.5f * tw) tip = tip0;
    }
    const float ip_prior = static_cast<float>(options.thumb_ip_fw) * fw;
    // The IP lies on the band's axis, `ip` beyond the level of the tip, on its creases, within
    // 0.5 FW of the prior: the labelled thumbs put it 0.98 to 1.72 FW from the tip. Further out
    // the edge of a nail seen from the side, crossing the axis, passes for a crease.
    const cv::Point2f axis_tip = bd.valid ? bd.tip + dot(tip - bd.tip, d) * d : tip;
    const float ip =
        sd > 0.f ? pipOnCreases(creaseProfile(grey, axis_tip, d, fw, ip_prior + 1.5f * fw),
                                ip_prior, sd * fw, 0.f, ip_prior - 0.5f * fw, ip_prior + 0.5f * fw)
                       .first
                 : ip_prior;
    const cv::Point2f ip_pos = axis_tip + ip * d;
    const float ip_to_mcp =
        std::max(0.2f * fw, static_cast<float>(options.thumb_mcp_fw) * fw - ip_prior);
    FingerBandOptions proximal;
    proximal.from_fw = 0.2f, proximal.to_fw = 1.6f, proximal.fit_to_fw = 1.4f,
    proximal.max_turn_deg = 30.f;
    const FingerBand bp =
        traceFingerBand(grey, frame.hand_mask, ip_pos, d, tw, 1.5f * ip_to_mcp, proximal);
    cv::Point2f dp = d, ip_on_axis = ip_pos;
    if (bp.valid) dp = bp.dir, ip_on_axis = bp.tip;
    // The thumb never lies across the index: a proximal band that would carry the MCP over the
    // index's axis (the thumb pressed against the index, its band running on into the palm) gives
    // way to the distal direction, turned away from the index as far as needed.
    const FingerResult& index = out.fingers[1];
    auto crossesIndex = [&](cv::Point2f mcp) {
      return segmentsCross(tip, mcp, index.tip.pos, index.mcp.pos) ||
             segmentsCross(ip_on_axis, mcp, index.tip.pos, index.mcp.pos);
    };
    if (crossesIndex(ip_on_axis + ip_to_mcp * dp)) {
      dp = d;
      const float away =
          cross(index.mcp.pos - index.tip.pos, tip - index.tip.pos) > 0.f ? 1.f : -1.f;
      for (int step = 1; step <= 6 && crossesIndex(ip_on_axis + ip_to_mcp * dp); ++step) {
        const float a = away * static_cast<float>(step * 5.0 * CV_PI / 180.0);
        dp = {d.x * std::cos(a) - d.y * std::sin(a), d.x * std::sin(a) + d.y * std::cos(a)};
      }
    }
    const cv::Point2f mcp_pos = ip_on_axis + ip_to_mcp * dp;
    const float conf = std::min(tg.tip_confidence[0], static_cast<float>(tg.thumb_confidence));
    fr.tip = kp(tip, tg.tip_confidence[0]);
    fr.pip = kp(ip_pos, conf * (bd.valid ? 1.f : 0.7f));
    fr.mcp = kp(mcp_pos, 0.7f * conf * (bp.valid ? 1.f : 0.7f));
    fr.dip = Keypoint{};
    fr.base = fr.mcp.pos;
    fr.direction = normalized(tip - fr.mcp.pos);
    fr.length_px = cv::norm(ip_pos - tip) + cv::norm(mcp_pos - ip_pos);
    fr.width_px = bd.valid ? bd.widthAt(ip + dot(tip - bd.tip, bd.dir) * -1.f) : 0.f;
    fr.centre_line = {tip, ip_pos, mcp_pos};
  }
  return out;
}

}  // namespace fj::core
