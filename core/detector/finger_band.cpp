#include "detector/finger_band.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "detector/geometry_util.h"

namespace fj::core {
namespace {

float interp(const std::vector<float>& s, const std::vector<float>& v, float at) {
  if (s.empty() || at < s.front() || at > s.back()) return 0.f;
  const float step = s.size() > 1 ? s[1] - s[0] : 1.f;
  const float x = (at - s.front()) / step;
  const std::size_t i = std::min(s.size() - 1, static_cast<std::size_t>(x));
  if (i + 1 >= s.size()) return v[i];
  const float f = x - static_cast<float>(i);
  return (1.f - f) * v[i] + f * v[i + 1];
}

// The boundary's offsets from the axis are kMinOffset..J px: the axis may start off-centre, so a
// boundary may lie close to it. State m of a boundary is the offset kMinOffset + m.
constexpr int kMinOffset = 1;

// One boundary of the band by dynamic programming over the levels. `side` is -1 (left) or +1
// (right); `edge_at[i]` is the state of the last hand sample before the outline at level i (-1
// where the band is inside the hand out to J). Evidence per level and offset: the crease response
// inside the hand, a fixed strong response on the last hand sample before the outline, nothing
// allowed beyond the outline. Moving sideways costs `lambda` per px; a weak pull towards half the
// expected width keeps the boundary from wandering into the finger where no line is visible.
float traceBoundary(const std::vector<float>& crease, const std::vector<int>& edge_at, int levels,
                    int J, int side, float fw, std::vector<float>& offset,
                    std::vector<unsigned char>& free_edge) {
  const int width = 2 * J + 1;
  const int jmin = kMinOffset;
  const int states = J - jmin + 1;
  const float edge_strength = 20.f, lambda = 1.5f, pull = 6.f / fw, crossed_free = 4.f;
  const float expected = 0.5f * fw;
  std::vector<float> score(static_cast<std::size_t>(states)), next(score.size());
  std::vector<int> back(static_cast<std::size_t>(levels * states), 0);
  // The pull towards half the expected width, per state.
  std::vector<float> pulled(static_cast<std::size_t>(states));
  for (int m = 0; m < states; ++m)
    pulled[m] = pull * std::abs(static_cast<float>(jmin + m) - expected);
  // A boundary is the first line out from the axis: a state beyond a crease at least as strong as
  // its own pays for having crossed it (a neighbour's far edge is not this finger's boundary).
  std::vector<float> evidence(static_cast<std::size_t>(states));
  for (int i = 0; i < levels; ++i) {
    const int edge = edge_at[i];
    const float* row = &crease[static_cast<std::size_t>(i * width + J)];
    // The strongest crease between the axis and each state (excluding the state's own line).
    float strongest = 0.f;
    for (int m = 0; m < states; ++m) {
      const float crossed = strongest;
      // A line a few px wide is one line: only what lies more than 2 px inside counts as crossed.
      if (m >= 2) strongest = std::max(strongest, row[side * (jmin + m - 2)]);
      if (edge >= 0 && m > edge) {  // beyond the outline
        evidence[m] = -1e6f;
        continue;
      }
      float e = m == edge ? edge_strength : row[side * (jmin + m)];
      e -= pulled[m];
      e -= std::max(0.f, crossed - crossed_free);
      evidence[m] = e;
    }
    int* from = &back[static_cast<std::size_t>(i * states)];
    if (i == 0) {
      for (int m = 0; m < states; ++m) next[m] = 0.f + evidence[m], from[m] = m;
    } else {
      // The best predecessor among m - 1, m, m + 1 (the first of equals), one step sideways
      // costing lambda.
      for (int m = 0; m < states; ++m) {
        float best = -1e9f;
        int arg = m;
        if (m > 0 && score[m - 1] - lambda > best) best = score[m - 1] - lambda, arg = m - 1;
        if (score[m] > best) best = score[m], arg = m;
        if (m + 1 < states && score[m + 1] - lambda > best)
          best = score[m + 1] - lambda, arg = m + 1;
        next[m] = best + evidence[m];
        from[m] = arg;
      }
    }
    score.swap(next);
  }
  int m = static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
  const float total = score[m];
  offset.assign(static_cast<std::size_t>(levels), 0.f);
  free_edge.assign(static_cast<std::size_t>(levels), 0);
  for (int i = levels - 1; i >= 0; --i) {
    const bool at_edge = m == edge_at[i];
    // On the outline the boundary lies half a sample beyond the last hand sample. Just inside the
    // outline the step to the table looks like a crease too: within 2 px it is the outline.
    offset[i] = static_cast<float>(side) * (static_cast<float>(jmin + m) + (at_edge ? 0.5f : 0.f));
    free_edge[i] = edge_at[i] >= 0 && m >= edge_at[i] - 2 ? 1 : 0;
    m = back[i * states + m];
  }
  return total;
}

}  // namespace

float FingerBand::widthAt(float at) const {
  if (s.empty()) return 0.f;
  return interp(s, right, at) - interp(s, left, at);
}

float FingerBand::centreOffsetAt(float at) const {
  if (s.empty()) return 0.f;
  return 0.5f * (interp(s, right, at) + interp(s, left, at));
}

float FingerBand::medianWidth(float from, float to) const {
  std::vector<float> w;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i] >= from && s[i] <= to) w.push_back(right[i] - left[i]);
  if (w.empty()) return 0.f;
  std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(w.size() / 2), w.end());
  return w[w.size() / 2];
}

namespace {

// Sizes of a finger's band, from the expected finger width and length (see traceFingerBand).
struct BandLayout {
  int J = 0, width = 0;  // samples across: offsets -J..J px
  int k = 0;             // crease half-width, px
  float from = 0.f, to = 0.f, fit_to = 0.f;
  BandLayout(float fw, float length, const FingerBandOptions& options)
      : J(std::max(3, static_cast<int>(std::ceil(1.0f * fw)))),
        width(2 * J + 1),
        k(std::max(1, static_cast<int>(std::lround(0.08f * fw)))),
        from(options.from_fw * fw),
        to(std::max(from + 4.f, options.to_fw * fw)),
        fit_to(std::max(from + 3.f, std::min(options.fit_to_fw * fw, length))) {}
};

// Moves `band.tip` across the axis so that the first level starts inside the finger. A tip on the
// outer corner of a cap (a touching finger's) puts the first level's centre near the outline:
// start half a finger width inside it (or in the middle of a narrower run).
void centreTip(const cv::Mat& mask, const BandLayout& lay, float fw, FingerBand& band) {
  const int J = lay.J;
  const cv::Point2f q = perp(band.dir), c = band.tip + lay.from * band.dir;
  int j0 = 0;
  if (!inMask(mask, c))
    for (int j = 1; j <= J && j0 == 0; ++j)
      j0 = inMask(mask, c + static_cast<float>(j) * q)   ? j
           : inMask(mask, c - static_cast<float>(j) * q) ? -j
                                                         : 0;
  const cv::Point2f c0 = c + static_cast<float>(j0) * q;
  int left = 0, right = 0;
  while (left < J && inMask(mask, c0 - static_cast<float>(left + 1) * q)) ++left;
  while (right < J && inMask(mask, c0 + static_cast<float>(right + 1) * q)) ++right;
  const float half = 0.5f * fw;
  float shift = static_cast<float>(j0);
  if (static_cast<float>(left + right) < fw)
    shift += 0.5f * static_cast<float>(right - left);
  else if (static_cast<float>(left) < half)
    shift += half - static_cast<float>(left);
  else if (static_cast<float>(right) < half)
    shift -= half - static_cast<float>(right);
  band.tip += shift * q;
}

// One trace along the current axis: samples the levels, traces both boundaries and sets the
// band's levels, boundaries and score. False (the band untouched) when the centre leaves the hand
// within 4 levels.
bool traceAlongAxis(const cv::Mat& grey, const cv::Mat& mask, const BandLayout& lay, float fw,
                    FingerBand& band) {
  const int J = lay.J, width = lay.width, k = lay.k;
  const cv::Point2f d = band.dir, q = perp(d);
  int levels = static_cast<int>((lay.to - lay.from) / band.step) + 1;
  std::vector<float> g(static_cast<std::size_t>(levels * width), 0.f);
  // Per level and side: the state of the last hand sample before the first one outside the hand,
  // going outwards from the centre (-1: none outside).
  std::vector<int> edge_left(static_cast<std::size_t>(levels), -1), edge_right(edge_left);
  int valid_levels = levels;
  for (int i = 0; i < levels; ++i) {
    const cv::Point2f c = band.tip + (lay.from + static_cast<float>(i) * band.step) * d;
    if (!inMask(mask, c)) {  // the centre left the hand: the band ends here
      valid_levels = i;
      break;
    }
    // The samples of a level lie on a segment (monotonic in j even when rounded): when both of its
    // ends are inside the image, all are.
    if (bilinearInside(grey, c + static_cast<float>(-J) * q) &&
        bilinearInside(grey, c + static_cast<float>(J) * q))
      for (int j = 0; j < width; ++j)
        g[i * width + j] = sampleBilinearInside(grey, c + static_cast<float>(j - J) * q);
    else
      for (int j = 0; j < width; ++j)
        g[i * width + j] = sampleBilinear(grey, c + static_cast<float>(j - J) * q);
    for (const int side : {-1, +1})
      for (int m = 0; kMinOffset + m <= J; ++m) {
        const int j = J + side * (kMinOffset + m);
        if (!inMask(mask, c + static_cast<float>(j - J) * q)) {
          (side < 0 ? edge_left : edge_right)[i] = std::max(0, m - 1);
          break;
        }
      }
  }
  levels = valid_levels;
  if (levels < 4) return false;
  std::vector<float> crease(static_cast<std::size_t>(levels * width), 0.f);
  for (int i = 0; i < levels; ++i)
    for (int j = k; j + k < width; ++j)
      crease[i * width + j] =
          0.5f * (g[i * width + j - k] + g[i * width + j + k]) - g[i * width + j];
  band.score = (traceBoundary(crease, edge_left, levels, J, -1, fw, band.left, band.left_free) +
                traceBoundary(crease, edge_right, levels, J, +1, fw, band.right, band.right_free)) /
               static_cast<float>(levels);
  band.s.resize(static_cast<std::size_t>(levels));
  for (int i = 0; i < levels; ++i) band.s[i] = lay.from + static_cast<float>(i) * band.step;
  return true;
}

// Corrects the band's axis by the centre line of its last trace, within max_turn_deg of `dir0n`
// (the initial direction, unit).
void refitAxis(const BandLayout& lay, float fw, cv::Point2f dir0n, const FingerBandOptions& options,
               FingerBand& band) {
  const cv::Point2f d = band.dir, q = perp(d);
  const int levels = static_cast<int>(band.s.size());
  // Fit the centre line o(s) = a + b s, twice, the second time without outliers.
  double a = 0.0, b = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    double sw = 0, ss = 0, so = 0, sss = 0, sso = 0;
    for (int i = 0; i < levels; ++i) {
      if (band.s[i] > lay.fit_to) break;
      const double o = 0.5 * (band.left[i] + band.right[i]);
      if (pass == 1 && std::abs(o - (a + b * band.s[i])) > 0.15 * fw) continue;
      sw += 1, ss += band.s[i], so += o, sss += band.s[i] * band.s[i], sso += band.s[i] * o;
    }
    const double det = sw * sss - ss * ss;
    if (sw < 3 || std::abs(det) < 1e-9) break;
    b = (sw * sso - ss * so) / det;
    a = (so - b * ss) / sw;
  }
  b = std::clamp(b, -0.4, 0.4);  // at most about 22 degrees per refit
  band.tip += static_cast<float>(a) * q;
  band.dir = normalized(d + static_cast<float>(b) * q);
  // Never further than max_turn_deg from the initial direction: a band that locks onto the
  // wrong lines must not carry the finger across its neighbours.
  const float limit = std::cos(options.max_turn_deg * static_cast<float>(CV_PI) / 180.f);
  if (dot(band.dir, dir0n) < limit) {
    const float sgn = cross(dir0n, band.dir) >= 0.f ? 1.f : -1.f;
    const float ang = sgn * options.max_turn_deg * static_cast<float>(CV_PI) / 180.f;
    band.dir = {dir0n.x * std::cos(ang) - dir0n.y * std::sin(ang),
                dir0n.x * std::sin(ang) + dir0n.y * std::cos(ang)};
  }
}

// Traces `band` from trace number `first` on to options.iterations, refitting the axis between
// traces; valid when every trace found the band.
void traceFrom(const cv::Mat& grey, const cv::Mat& mask, const BandLayout& lay, float fw,
               cv::Point2f dir0n, const FingerBandOptions& options, int first, FingerBand& band) {
  for (int iter = first;; ++iter) {
    if (!traceAlongAxis(grey, mask, lay, fw, band)) return;
    if (iter == options.iterations) break;
    refitAxis(lay, fw, dir0n, options, band);
  }
  band.valid = true;
}

}  // namespace

FingerBand traceFingerBand(const cv::Mat& grey, const cv::Mat& mask, cv::Point2f tip0,
                           cv::Point2f dir0, float fw, float length,
                           const FingerBandOptions& options) {
  FingerBand band;
  band.tip = tip0;
  band.dir = normalized(dir0);
  if (fw < 4.f || grey.empty() || mask.empty()) return band;
  const BandLayout lay(fw, length, options);
  centreTip(mask, lay, fw, band);
  traceFrom(grey, mask, lay, fw, normalized(dir0), options, 0, band);
  return band;
}

FingerBand traceFingerBandFrom(const cv::Mat& grey, const cv::Mat& mask, cv::Point2f tip0,
                               const std::vector<cv::Point2f>& directions, float fw, float length,
                               const FingerBandOptions& options) {
  FingerBandOptions once = options;
  once.iterations = 0;
  float best = -1e9f;
  FingerBand best_band;
  cv::Point2f best_dir = directions.empty() ? cv::Point2f(0.f, 1.f) : directions.front();
  for (const cv::Point2f& d : directions) {
    FingerBand b = traceFingerBand(grey, mask, tip0, d, fw, length, once);
    if (b.valid && b.score > best) best = b.score, best_dir = d, best_band = std::move(b);
  }
  // The best band is its direction's full trace stopped after the first trace: continue it.
  if (!best_band.valid) return traceFingerBand(grey, mask, tip0, best_dir, fw, length, options);
  if (options.iterations == 0) return best_band;
  const BandLayout lay(fw, length, options);
  best_band.valid = false;
  refitAxis(lay, fw, normalized(best_dir), options, best_band);
  traceFrom(grey, mask, lay, fw, normalized(best_dir), options, 1, best_band);
  return best_band;
}

cv::Point2f distalEndOnAxis(const std::vector<cv::Point2f>& contour, int near_index, int window,
                            cv::Point2f point, cv::Point2f dir, float half_width) {
  const int n = static_cast<int>(contour.size());
  const int lo = std::max(0, near_index - window), hi = std::min(n - 1, near_index + window);
  float best = 1e9f;
  cv::Point2f out = point;
  // Where the outline crosses the axis; the most distal crossing is the finger's end.
  for (int k = lo; k < hi; ++k) {
    const cv::Point2f a = contour[k] - point, b = contour[k + 1] - point;
    const float ca = cross(dir, a), cb = cross(dir, b);
    if ((ca > 0.f) == (cb > 0.f) && ca != 0.f) continue;
    const float t = ca == cb ? 0.f : ca / (ca - cb);
    const cv::Point2f c = a + t * (b - a);
    if (dot(c, dir) < best) best = dot(c, dir), out = point + c;
  }
  if (best < 1e8f) return out;
  // No crossing (the axis misses the cap): the outline point nearest to the axis, if near.
  float nearest = half_width;
  for (int k = lo; k <= hi; ++k) {
    const float off = std::abs(cross(dir, contour[k] - point));
    if (off < nearest) nearest = off, out = contour[k];
  }
  return out;
}

std::vector<cv::Point2f> traceWeb(const cv::Mat& grey, cv::Point2f start, cv::Point2f dir, float fw,
                                  float max_len, float max_ratio) {
  std::vector<cv::Point2f> out{start};
  const int steps = std::max(2, static_cast<int>(max_len));
  const int J = std::max(2, static_cast<int>(std::lround(0.35f * fw)));
  const int width = 2 * J + 1;
  const cv::Point2f u = normalized(dir), q = perp(u);
  std::vector<float> g(static_cast<std::size_t>(steps * width));
  for (int si = 0; si < steps; ++si) {
    const cv::Point2f c = start + static_cast<float>(si) * u;
    float* row = &g[static_cast<std::size_t>(si * width)];
    // As in a band level: when both ends of the step's samples are inside the image, all are.
    if (bilinearInside(grey, c + static_cast<float>(-J) * q) &&
        bilinearInside(grey, c + static_cast<float>(J) * q))
      for (int j = 0; j < width; ++j)
        row[j] = sampleBilinearInside(grey, c + static_cast<float>(j - J) * q);
    else
      for (int j = 0; j < width; ++j)
        row[j] = sampleBilinear(grey, c + static_cast<float>(j - J) * q);
  }
  // Darkest continuous line: minimise the summed grey level, one px sideways per step at most.
  const float lambda = 3.f;
  std::vector<float> cost(static_cast<std::size_t>(width)), next(cost.size());
  std::vector<int> back(g.size(), 0);
  for (int j = 0; j < width; ++j) cost[j] = g[j] + 2.f * static_cast<float>(std::abs(j - J));
  for (int si = 1; si < steps; ++si) {
    for (int j = 0; j < width; ++j) {
      float best = 1e9f;
      int arg = j;
      for (int dj = -1; dj <= 1; ++dj) {
        const int pj = j + dj;
        if (pj < 0 || pj >= width) continue;
        const float v = cost[pj] + lambda * static_cast<float>(std::abs(dj));
        if (v < best) best = v, arg = pj;
      }
      next[j] = best + g[si * width + j];
      back[si * width + j] = arg;
    }
    cost.swap(next);
  }
  std::vector<int> path(static_cast<std::size_t>(steps));
  path[steps - 1] = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  for (int si = steps - 1; si > 0; --si) path[si - 1] = back[si * width + path[si]];
  // Walk from the notch while the line stays dark against the skin beside it. The darkness is
  // judged smoothed along the line (over about a third of a finger width): a crease that fades
  // slowly would otherwise end wherever the sensor noise first crosses the threshold, and the web,
  // and with it the fingers' lengths, would jump from frame to frame.
  const int fade = std::max(2, static_cast<int>(0.15f * fw));
  std::vector<float> dark(static_cast<std::size_t>(steps), 0.f);
  for (int si = 0; si < steps; ++si) {
    const cv::Point2f c = start + static_cast<float>(si) * u + static_cast<float>(path[si] - J) * q;
    // The skin beside the line: the brighter samples out to J on either side (a knuckle's crease
    // may reach the line on one side or both).
    std::array<float, 8> sv{};
    for (int t = 0; t < 4; ++t) {
      const float off = static_cast<float>(J) * (0.55f + 0.15f * static_cast<float>(t));
      sv[2 * t] = sampleBilinear(grey, c - off * q);
      sv[2 * t + 1] = sampleBilinear(grey, c + off * q);
    }
    std::nth_element(sv.begin(), sv.begin() + 5, sv.end());
    const float side = sv[5];
    // > 0 where the line is darker than max_ratio times the skin beside it.
    dark[si] = side > 1.f ? max_ratio - g[si * width + path[si]] / side : -1.f;
  }
  const int half = std::max(1, static_cast<int>(0.17f * fw));
  int end = 0, bright = 0;
  for (int si = 0; si < steps; ++si) {
    float sum = 0.f;
    int n = 0;
    for (int k = std::max(0, si - half); k <= std::min(steps - 1, si + half); ++k)
      sum += dark[k], ++n;
    if (sum / static_cast<float>(n) > 0.f) {
      end = si, bright = 0;
    } else if (++bright >= fade && static_cast<float>(si) > 0.3f * fw) {
      break;  // (between two round tips the notch opens onto the table before the crease begins)
    }
  }
  for (int si = 1; si <= end; ++si)
    out.push_back(start + static_cast<float>(si) * u + static_cast<float>(path[si] - J) * q);
  return out;
}

}  // namespace fj::core
