#include "detector/tips_gaps.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "detector/geometry_util.h"

namespace fj::core {
namespace {

// Circular Gaussian smoothing of a closed contour.
std::vector<cv::Point2f> smoothContour(const std::vector<cv::Point>& c, double sigma) {
  const int n = static_cast<int>(c.size());
  std::vector<cv::Point2f> out(static_cast<std::size_t>(n));
  if (sigma <= 0.0) {
    for (int i = 0; i < n; ++i) out[i] = cv::Point2f(c[i]);
    return out;
  }
  const int r = std::max(1, static_cast<int>(std::ceil(2.5 * sigma)));
  std::vector<float> k(static_cast<std::size_t>(2 * r + 1));
  float ks = 0.f;
  for (int j = -r; j <= r; ++j)
    ks += k[j + r] = static_cast<float>(std::exp(-0.5 * j * j / (sigma * sigma)));
  for (auto& v : k) v /= ks;
  for (int i = 0; i < n; ++i) {
    cv::Point2f s(0.f, 0.f);
    for (int j = -r; j <= r; ++j) s += k[j + r] * cv::Point2f(c[((i + j) % n + n) % n]);
    out[i] = s;
  }
  return out;
}

// The line (valley or ridge) between two touching fingers, from the notch towards the palm.
// A minimal-cost path through a corridor along `dir` (dynamic programming over the across-line
// offset, one px per step, at most one px sideways per step) maximises the across-line second
// difference of the grey image; the line ends where that contrast fades for a stretch of 0.3 FW or
// where the path reaches the table (an open web). Returns the points from `start` to the end.
std::vector<cv::Point2f> traceValley(const cv::Mat& grey, const cv::Mat& mask, cv::Point2f start,
                                     cv::Point2f dir, double fw, double max_len) {
  const int steps = std::max(2, static_cast<int>(max_len));
  const int J = std::max(2, static_cast<int>(std::lround(0.35 * fw)));
  const int width = 2 * J + 1;
  const float half = static_cast<float>(std::max(1.5, 0.25 * fw));
  const cv::Point2f q(-dir.y, dir.x);
  std::vector<float> resp(static_cast<std::size_t>(steps * width));
  for (int si = 0; si < steps; ++si)
    for (int j = -J; j <= J; ++j) {
      const cv::Point2f c = start + static_cast<float>(si + 1) * dir + static_cast<float>(j) * q;
      resp[si * width + j + J] =
          sampleBilinear(grey, c) -
          0.5f * (sampleBilinear(grey, c - half * q) + sampleBilinear(grey, c + half * q));
    }
  // Polarity from the first finger width: a dark crease (shadow) or a light slit (table).
  double dark = 0.0, light = 0.0;
  for (int si = 0; si < std::min(steps, static_cast<int>(fw)); ++si) {
    float mn = 1e9f, mx = -1e9f;
    for (int j = 0; j < width; ++j)
      mn = std::min(mn, resp[si * width + j]), mx = std::max(mx, resp[si * width + j]);
    dark += -mn, light += mx;
  }
  const float polarity = dark >= light ? -1.f : 1.f;
  for (auto& v : resp) v *= polarity;

  const float lambda = 2.5f;
  std::vector<float> score(resp.begin(), resp.begin() + width);
  for (int j = 0; j < width; ++j) score[j] -= 0.3f * std::abs(j - J);  // start near the notch
  std::vector<int> back(static_cast<std::size_t>(steps * width), 0);
  for (int si = 1; si < steps; ++si) {
    std::vector<float> next(static_cast<std::size_t>(width));
    for (int j = 0; j < width; ++j) {
      float best = -1e9f;
      int arg = j;
      for (int dj = -1; dj <= 1; ++dj) {
        const int pj = j + dj;
        if (pj < 0 || pj >= width) continue;
        const float v = score[pj] - lambda * std::abs(dj);
        if (v > best) best = v, arg = pj;
      }
      next[j] = best + resp[si * width + j];
      back[si * width + j] = arg;
    }
    score.swap(next);
  }
  std::vector<int> path(static_cast<std::size_t>(steps));
  path[steps - 1] = static_cast<int>(std::max_element(score.begin(), score.end()) - score.begin());
  for (int si = steps - 1; si > 0; --si) path[si - 1] = back[si * width + path[si]];

  // Walk the optimal path from the notch; stop where the contrast fades or the table begins.
  const float contrast = 2.0f;
  const int fade = std::max(2, static_cast<int>(0.3 * fw));
  std::vector<cv::Point2f> out{start};
  int weak = 0, end = 0;
  for (int si = 0; si < steps; ++si) {
    const cv::Point2f c =
        start + static_cast<float>(si + 1) * dir + static_cast<float>(path[si] - J) * q;
    if (!inMask(mask, c)) {
      end = si + 1;  // reached the table through the slit: that is the web
      break;
    }
    float v = 0.f;
    int cnt = 0;
    for (int k = std::max(0, si - 1); k <= std::min(steps - 1, si + 1); ++k, ++cnt)
      v += resp[k * width + path[k]];
    v /= static_cast<float>(cnt);
    if (v < contrast) {
      if (++weak >= fade) break;
    } else {
      weak = 0;
      end = si + 1;
    }
  }
  for (int si = 0; si < end; ++si)
    out.push_back(start + static_cast<float>(si + 1) * dir + static_cast<float>(path[si] - J) * q);
  return out;
}

}  // namespace

// Depth of the deepest outline point between contour indices ka < kb below the chord joining
// them, and the width of that concavity at half its depth (between its two walls).
BayShape bayShape(const std::vector<cv::Point2f>& contour, int ka, int kb) {
  BayShape out;
  if (kb <= ka + 1) return out;
  const cv::Point2f a = contour[ka], u = normalized(contour[kb] - a);
  int deepest = ka;
  for (int k = ka + 1; k < kb; ++k) {
    const float h = std::abs(cross(u, contour[k] - a));
    if (h > out.depth) out.depth = h, deepest = k;
  }
  int left = deepest, right = deepest;
  while (left > ka && std::abs(cross(u, contour[left] - a)) > 0.5f * out.depth) --left;
  while (right < kb && std::abs(cross(u, contour[right] - a)) > 0.5f * out.depth) ++right;
  out.width_at_half = static_cast<float>(cv::norm(contour[right] - contour[left]));
  return out;
}

std::optional<double> nailBayPairCost(const std::vector<cv::Point2f>& contour, int ka, int kb,
                                      double fw) {
  const double apart = cv::norm(contour[kb] - contour[ka]);
  const double s = apart / fw;
  if (s >= 1.1) return std::nullopt;
  const BayShape bay = bayShape(contour, ka, kb);
  if (bay.depth > kMaxNailBayDepthFw * fw) return std::nullopt;
  const double wide = bay.width_at_half / std::max(1e-6, apart);
  return 2.0 * std::clamp((s - 0.6) / 0.5, 0.0, 1.0) * (wide >= 0.55 ? 0.25 : 1.0);
}

// Chooses five of the fingertip candidates (sorted along the contour; a merged pair spans both of
// its caps) as the hand's tips: the choice that best fits a flat hand. Each chosen candidate gains
// its cap turning (and pays its prior cost); long fingertips lie well outside the palm; the thumb,
// at one end, lies well away from the index with a deep web between them; neighbouring long
// fingertips are at least about a finger width apart; a candidate left out must be explained (a
// corner of a chosen tip, or a bump near the palm). Costs in units of a half turn. Dynamic
// programming, O(N^2) per thumb end for N candidates.
std::array<int, 5> selectFiveTips(const std::vector<cv::Point2f>& contour,
                                  const std::vector<TipCandidate>& cand, cv::Point2f palm, double R,
                                  double fw, int thumb_end_only, double* cost_out,
                                  bool require_gaps) {
  const int n = static_cast<int>(cand.size());
  auto rho = [&](int i) { return cv::norm(cand[i].pos - palm) / R; };
  // A long fingertip lies at least kMinLongTipRho palm radii from the palm centre (in the labels
  // the little finger's tip does at 1.6 and more): nearer, a cap is a corner of the palm.
  auto unary = [&](int i, bool thumb) {
    if (!thumb && rho(i) < kMinLongTipRho) return 1e18;
    const double min_rho = thumb ? 1.05 : 1.5;
    return -cand[i].turn / CV_PI + cand[i].cost + 2.0 * std::max(0.0, min_rho - rho(i));
  };
  // A candidate left out must be explained: a second corner of a chosen neighbouring tip, or a
  // bump near the palm (at a web, a knuckle); one far out from the palm is a missed fingertip.
  // Merged pairs are alternatives, not outline features: leaving them out costs nothing.
  auto leftOut = [&](int m) {
    if (cand[m].first != cand[m].last) return 0.0;
    return cand[m].turn / CV_PI * std::clamp((rho(m) - 1.2) / 0.6, 0.0, 1.0);
  };
  // Within 0.85 FW of a chosen tip, and no further out from the palm, a candidate is that tip's
  // second corner.
  auto cornerOf = [&](int m, int i) {
    return cv::norm(cand[m].pos - cand[i].pos) / fw <= 0.85 && rho(m) <= rho(i);
  };
  auto skipped = [&](int i, int j) {  // candidates strictly between chosen i and j
    double c = 0.0;
    for (int m = 0; m < n; ++m) {
      if (cand[m].first <= cand[i].last || cand[m].last >= cand[j].first) continue;
      if (!cornerOf(m, i) && !cornerOf(m, j)) c += leftOut(m);
    }
    return c;
  };
  auto depth = [&](int i, int j) {
    return bayShape(contour, cand[i].last, cand[j].first).depth / fw;
  };
  // Neighbouring tips need a gap between them: some outline point between their caps lies on the
  // palm's side of the line joining them. Two corners of one cap, or a finger ring's bumps, have
  // none; such a choice must give way to the next best.
  // Memoised: the dynamic programme asks for the same pair at every level.
  std::vector<signed char> gap_known(static_cast<std::size_t>(n * n), -1);
  auto hasGap = [&](int i, int j) {
    signed char& known = gap_known[static_cast<std::size_t>(i * n + j)];
    if (known >= 0) return known == 1;
    const cv::Point2f a = cand[i].pos;
    cv::Point2f nrm = perp(normalized(cand[j].pos - a));
    if (dot(nrm, palm - 0.5f * (a + cand[j].pos)) < 0) nrm = -nrm;
    known = 0;
    for (int k = cand[i].last + 1; k < cand[j].first && known == 0; ++k)
      if (dot(contour[k] - a, nrm) > 0.f) known = 1;
    return known == 1;
  };
  // The thumb is the end of a long protrusion: the web between it and the index lies deep below
  // the line joining their tips (a bump at the web has no such depth).
  auto pair = [&](int i, int j, bool thumb) {
    if (cand[j].first <= cand[i].last) return 1e18;  // overlapping spans
    if (require_gaps && !hasGap(i, j)) return 1e18;
    const double s = cv::norm(cand[i].pos - cand[j].pos) / fw;
    if (thumb)
      return 4.0 * std::max(0.0, 2.0 - s) + 3.0 * std::max(0.0, 1.2 - depth(i, j)) + skipped(i, j);
    return 4.0 * std::max(0.0, 0.85 - s) + std::max(0.0, s - 3.5) + skipped(i, j);
  };
  auto outsideCost = [&](int i, bool before) {  // candidates beyond a chosen end
    double c = 0.0;
    for (int m = 0; m < n; ++m)
      if ((before ? cand[m].last < cand[i].first : cand[m].first > cand[i].last) &&
          !cornerOf(m, i))
        c += leftOut(m);
    return c;
  };
  double best_cost = 1e17;
  std::array<int, 5> best{-1, -1, -1, -1, -1};
  for (int thumb_end = 0; thumb_end < 2; ++thumb_end) {
    if (thumb_end_only >= 0 && thumb_end != thumb_end_only) continue;
    auto isThumb = [&](int slot) { return thumb_end == 0 ? slot == 0 : slot == 4; };
    // cost[i][j]: best cost of choosing j+1 tips, the last being candidate i.
    std::vector<std::array<double, 5>> cost(static_cast<std::size_t>(n));
    std::vector<std::array<int, 5>> from(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
      cost[i].fill(1e18);
      cost[i][0] = unary(i, isThumb(0)) + outsideCost(i, true);
      for (int j = 1; j < 5; ++j)
        for (int p = 0; p < i; ++p) {
          if (cost[p][j - 1] >= 1e17) continue;
          const double u = unary(i, isThumb(j));
          if (u >= 1e17) continue;
          const double c = cost[p][j - 1] + u + pair(p, i, isThumb(j - 1) || isThumb(j));
          if (c < cost[i][j]) cost[i][j] = c, from[i][j] = p;
        }
    }
    for (int i = 0; i < n; ++i) {
      if (cost[i][4] >= 1e17) continue;
      const double c = cost[i][4] + outsideCost(i, false);
      if (c >= best_cost) continue;
      best_cost = c;
      int cur = i;
      for (int j = 4; j >= 0; --j) {
        best[j] = cur;
        if (j > 0) cur = from[cur][j];
      }
    }
  }
  if (cost_out) *cost_out = best_cost;
  return best;
}

Handedness handednessFromThumb(cv::Point2f centre, cv::Point2f finger_direction,
                               cv::Point2f thumb_tip, bool palm_faces_camera) {
  const float c = cross(finger_direction, thumb_tip - centre);
  if (c == 0.f) return Handedness::Unknown;
  const bool right = (c < 0.f) != palm_faces_camera;
  return right ? Handedness::Right : Handedness::Left;
}

TipsGaps findTipsAndGaps(const cv::Mat& grey, const SegmentationResult& seg, const HandFrame& frame,
                         const TipsGapsOptions& options, const HandFrameOptions& frame_options) {
  TipsGaps r;
  const int n = static_cast<int>(seg.contour.size());
  const std::vector<cv::Point2f> smooth = smoothContour(seg.contour, options.contour_smoothing_px);

  // Unroll the closed contour so that it starts on the forearm side: the fingers then form one
  // contiguous stretch and no search wraps around.
  int start = 0;
  {
    int best_len = 0, run = 0, run_start = 0;
    for (int k = 0; k < 2 * n; ++k) {
      const int i = k % n;
      if (frame.excluded[i]) {
        if (run == 0) run_start = i;
        if (++run > best_len && run <= n) best_len = run, start = (run_start + run / 2) % n;
      } else {
        run = 0;
      }
    }
    if (best_len == 0) {
      float umin = 1e9f;
      for (int i = 0; i < n; ++i) {
        const float u = dot(smooth[i] - frame.centre, frame.axis_main);
        if (u < umin) umin = u, start = i;
      }
    }
  }
  r.contour.resize(static_cast<std::size_t>(n));
  r.excluded.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    r.contour[k] = smooth[(start + k) % n];
    r.excluded[k] = frame.excluded[(start + k) % n];
  }
  r.excluded[0] = 1;  // the start is a barrier even for a hand without forearm contact

  const cv::Point2f P = frame.palm_centre;
  const double R = frame.palm_radius;
  // Fingertip candidates: rounded ends. Along the contour the tangent turns by about half a turn
  // around a fingertip cap (less when a neighbour touches it), over an arc of about pi/2 finger
  // widths; elsewhere the outline of a flat hand turns slowly or the other way (gaps). Candidates
  // are the local maxima of the convex turning over that arc, away from the forearm and the image
  // edge, and clearly outside the palm. A short finger pressed against a long one is found the same
  // way, which distances from any centre cannot do.
  const int half = std::max(3, static_cast<int>(std::lround(0.35 * R)));
  const int clear = std::max(3, static_cast<int>(0.4 * R));
  std::vector<double> theta(static_cast<std::size_t>(n));
  {
    double prev = 0.0, acc = 0.0;
    for (int k = 0; k < n; ++k) {
      const cv::Point2f t = r.contour[std::min(n - 1, k + 1)] - r.contour[std::max(0, k - 1)];
      const double a = std::atan2(t.y, t.x);
      if (k > 0) {
        double da = a - prev;
        while (da > CV_PI) da -= 2 * CV_PI;
        while (da < -CV_PI) da += 2 * CV_PI;
        acc += da;
      } else {
        acc = a;
      }
      theta[k] = acc;
      prev = a;
    }
  }
  // Orientation: a closed outline turns by +2 pi or -2 pi in total; convex turning has that sign.
  double signed_area = 0.0;
  for (int k = 0; k < n; ++k) {
    const cv::Point2f& p = r.contour[k];
    const cv::Point2f& q = r.contour[(k + 1) % n];
    signed_area += static_cast<double>(p.x) * q.y - static_cast<double>(q.x) * p.y;
  }
  const double convex_sign =
      signed_area > 0 ? 1.0 : -1.0;  // image y down: positive area is clockwise on screen
  // Cap turning at k: the largest convex turn of an arc [a, b] with k - half <= a <= k <= b <=
  // k + half. A shallow notch just beyond a cap (a short finger pressed against a long one, a thumb
  // lying along the index) turns the tangent back, which an end-to-end difference would subtract.
  std::vector<double> turn(static_cast<std::size_t>(n), -1e9);
  std::vector<int> arc_a(static_cast<std::size_t>(n), 0), arc_b(static_cast<std::size_t>(n), 0);
  for (int k = half; k + half < n; ++k) {
    double lo = 1e18, hi = -1e18;
    for (int j = k - half; j <= k; ++j)
      if (convex_sign * theta[j] < lo) lo = convex_sign * theta[j], arc_a[k] = j;
    for (int j = k; j <= k + half; ++j)
      if (convex_sign * theta[j] > hi) hi = convex_sign * theta[j], arc_b[k] = j;
    turn[k] = hi - lo;
  }
  // Local bending at a tenth of a finger: negative inside a notch between two touching tips.
  const int wl = std::max(2, static_cast<int>(0.08 * R));
  auto localTurn = [&](int k) {
    return convex_sign * (theta[std::min(n - 1, k + wl)] - theta[std::max(0, k - wl)]);
  };
  const double min_turn = options.min_tip_turn_deg * CV_PI / 180.0;
  // The finger width before any finger is known, from the palm's inscribed radius.
  const double fw0 = kFingerWidthPerPalmRadius * R;
  struct Cand {
    int k;                    // contour index of the apex (of the bay bottom for a merged pair)
    float score;              // cap turning, rad
    int first = 0, last = 0;  // contour span of the caps it is made of
    cv::Point2f pos;          // the tip, proc px
    double cost = 0.0;        // prior cost of taking two caps as one fingertip (merged pairs)
  };
  std::vector<Cand> cands;
  // A fingertip pressed against a longer neighbour turns only by its free side, less when it leans
  // on the neighbour, before the notch between the two (the outline then runs on along the
  // neighbour's side): beside such a notch, within the cap's arc, 0.85 of the turn suffices. (0.75
  // to 0.85 gave about the same on the photos and the synthetic hands; from 0.7 down palm corners
  // beside a web pass too, and the dark-table photos lose.)
  std::vector<double> need(static_cast<std::size_t>(n), min_turn);
  {
    const double notch = -0.5;  // rad over the local window: a sharp concave bend
    std::vector<int> notches_before(static_cast<std::size_t>(n) + 1, 0);  // prefix counts
    for (int j = 0; j < n; ++j) notches_before[j + 1] = notches_before[j] + (localTurn(j) < notch);
    for (int k = half; k + half < n; ++k)
      if (notches_before[k + half + 1] > notches_before[k - half]) need[k] = 0.85 * min_turn;
  }
  // A cap: a run of points that see a large convex turn and do not bend the concave way
  // themselves. Its apex is the point furthest from the chord across the run's arc.
  for (int k = half; k + half < n;) {
    if (turn[k] < need[k] || localTurn(k) < 0.0) {
      ++k;
      continue;
    }
    int e = k;
    double best_turn = turn[k];
    int a = arc_a[k], b = arc_b[k];
    while (e + 1 + half < n && turn[e + 1] >= need[e + 1] && localTurn(e + 1) >= 0.0) {
      ++e;
      best_turn = std::max(best_turn, turn[e]);
      a = std::min(a, arc_a[e]);
      b = std::max(b, arc_b[e]);
    }
    const int run_from = k;
    k = e + 1;
    const cv::Point2f u = normalized(r.contour[b] - r.contour[a]);
    int apex = (run_from + e) / 2;
    float best = -1e9f;
    for (int j = std::max(a, run_from - half / 2); j <= std::min(b, e + half / 2); ++j) {
      const float h = std::abs(cross(u, r.contour[j] - r.contour[a]));
      if (h > best) best = h, apex = j;
    }
    if (r.excluded[apex]) continue;
    if (best < options.min_tip_prominence * R) continue;  // a flat bend, not a cap
    if (cv::norm(r.contour[apex] - P) < options.min_tip_distance * R) continue;
    bool near_excluded = false;
    for (int j = std::max(0, apex - clear); j <= std::min(n - 1, apex + clear) && !near_excluded;
         ++j)
      near_excluded = r.excluded[j] != 0;
    if (near_excluded) continue;
    cands.push_back({apex, static_cast<float>(best_turn), apex, apex, r.contour[apex]});
  }
  // A blunt fingertip shows two corners with a straight stretch between them (no notch to a
  // touching neighbour): one tip, whose apex is the point furthest from the chord across both.
  {
    const int w = std::max(2, static_cast<int>(0.08 * R));
    auto concaveBetween = [&](int a, int b) {
      for (int j = a; j <= b; ++j) {
        const int j0 = std::max(0, j - w), j1 = std::min(n - 1, j + w);
        if (convex_sign * (theta[j1] - theta[j0]) < -15.0 * CV_PI / 180.0) return true;
      }
      return false;
    };
    std::vector<Cand> merged;
    for (const Cand& c : cands) {
      if (!merged.empty() && cv::norm(c.pos - merged.back().pos) < fw0 &&
          !concaveBetween(merged.back().k, c.k)) {
        Cand& m = merged.back();
        const int a = std::max(0, m.k - half), b = std::min(n - 1, c.k + half);
        const cv::Point2f u = normalized(r.contour[b] - r.contour[a]);
        int apex = m.k;
        float best = -1e9f;
        for (int j = m.k; j <= c.k; ++j) {
          const float h = std::abs(cross(u, r.contour[j] - r.contour[a]));
          if (h > best) best = h, apex = j;
        }
        m = {apex, std::max(m.score, c.score), m.first, c.last, r.contour[apex]};
      } else {
        merged.push_back(c);
      }
    }
    cands = std::move(merged);
  }
  for (const auto& c : cands) r.candidates.push_back(c.pos), r.candidate_turn.push_back(c.score);
  if (cands.size() < static_cast<std::size_t>(kFingerCount)) {
    r.reason = Reason::TooFewFingertips;
    return r;
  }
  // A fingertip whose pale or dark nail was lost to the table shows two horns (the nail folds) with
  // a bay between them, where two touching fingertips show a narrow notch. Each close pair of
  // neighbouring candidates with a bay no deeper than a nail is also offered as one tip (the middle
  // of the bay's mouth), at the cost nailBayPairCost gives. Without the depth limit, the corners of
  // two fingertips spread a little apart, the slit between them wide, passed for the horns of one
  // (white Hand_0000843: its ring and middle fingertips taken for one tip, its little finger left
  // out).
  {
    const std::size_t real = cands.size();
    for (std::size_t i = 0; i + 1 < real; ++i) {
      const Cand& c1 = cands[i];
      const Cand& c2 = cands[i + 1];
      const std::optional<double> cost = nailBayPairCost(r.contour, c1.k, c2.k, fw0);
      if (!cost) continue;
      const cv::Point2f mouth = 0.5f * (c1.pos + c2.pos);
      int k_mid = c1.k;
      float best = 1e9f;
      for (int j = c1.k; j <= c2.k; ++j) {
        const float d = static_cast<float>(cv::norm(r.contour[j] - mouth));
        if (d < best) best = d, k_mid = j;
      }
      cands.push_back({k_mid, std::max(c1.score, c2.score), c1.first, c2.last, mouth, *cost});
    }
    std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) {
      return a.first != b.first ? a.first < b.first : a.last < b.last;
    });
  }
  // The five tips for each end the thumb may be at; the thumb's own evidence decides between the
  // two. The thumb is the end tip set furthest apart from its neighbour (the widest angle at the
  // palm centre) with the deepest gap: the thumb-index web reaches nearer the palm than
  // ring-little. The angle counts twice: on the 11k photos it is the clearer cue (on 1 of 630
  // correctly oriented hands it favours the other end, the webs' depths on 159), and a thumb lying
  // close along the index, its web shallow, must not be outvoted by its web. A choice whose thumb
  // that evidence puts at the other end pays for it (a hand model that only fits with a palm corner
  // as its thumb is no hand).
  std::vector<TipCandidate> tc;
  for (const Cand& c : cands) tc.push_back({c.pos, c.score, c.first, c.last, c.cost});
  struct Choice {
    bool ok = false;
    double total = 1e18, score = 0.0;
    std::vector<Cand> five;
    std::array<int, 4> gk{};
    std::array<double, 4> gdepth{};
  };
  std::array<Choice, 2> choice;
  bool gap_failed = false;  // five tips would fit a hand but for a gap between two of them
  for (int end = 0; end < 2; ++end) {
    Choice& ch = choice[end];
    double cost = 0.0;
    const std::array<int, 5> pick = selectFiveTips(r.contour, tc, P, R, fw0, end, &cost);
    if (pick[0] < 0) {
      gap_failed =
          gap_failed || selectFiveTips(r.contour, tc, P, R, fw0, end, nullptr, false)[0] >= 0;
      continue;
    }
    for (int i : pick) ch.five.push_back(cands[i]);
    // Gaps: the deepest edge point between neighbouring tips, measured from their chord (on the
    // palm's side of it: the choice requires that).
    for (int g = 0; g < 4; ++g) {
      const cv::Point2f a = ch.five[g].pos, b = ch.five[g + 1].pos;
      cv::Point2f nrm = perp(normalized(b - a));
      if (dot(nrm, P - 0.5f * (a + b)) < 0) nrm = -nrm;
      double best = -1e9;
      for (int k = ch.five[g].last + 1; k < ch.five[g + 1].first; ++k) {
        const double depth = dot(r.contour[k] - a, nrm);
        if (depth > best) best = depth, ch.gk[g] = k;
      }
      ch.gdepth[g] = best;
    }
    auto angleAt = [&](int i, int j) {
      const cv::Point2f u = normalized(ch.five[i].pos - P), v = normalized(ch.five[j].pos - P);
      return std::acos(std::clamp(dot(u, v), -1.f, 1.f)) + 1e-3f;
    };
    const double gap_first = cv::norm(r.contour[ch.gk[0]] - P) + 1e-3,
                 gap_last = cv::norm(r.contour[ch.gk[3]] - P) + 1e-3;
    ch.score = 2.0 * std::log(angleAt(0, 1) / angleAt(3, 4)) + std::log(gap_last / gap_first);
    const double agree = end == 0 ? ch.score : -ch.score;  // > 0: the thumb is where it was put
    if (agree < -0.2) continue;  // its own evidence says the thumb is at the other end
    ch.ok = true;
    ch.total = cost + 2.0 * std::max(0.0, -agree);
  }
  const int end = choice[0].total <= choice[1].total ? 0 : 1;
  if (!choice[end].ok) {
    r.reason = gap_failed ? Reason::GapNotFound : Reason::TooFewFingertips;
    return r;
  }
  cands = choice[end].five;
  const std::array<int, 4> gk = choice[end].gk;
  const std::array<double, 4> gdepth = choice[end].gdepth;
  r.cap_width = fw0;
  r.thumb_confidence = 1.0 - std::exp(-2.0 * std::abs(choice[end].score));
  const bool thumb_first = end == 0;
  r.contour_reversed = !thumb_first;
  for (int f = 0; f < kFingerCount; ++f) {
    const int c = thumb_first ? f : kFingerCount - 1 - f;
    r.tip_at[f] = cands[c].k;
    r.tips[f] = cands[c].pos;
    r.tip_confidence[f] = static_cast<float>(std::min(1.0, cands[c].score / CV_PI));
  }
  for (int g = 0; g < 4; ++g) {
    const int c = thumb_first ? g : 3 - g;
    r.gap_at[g] = gk[c];
    r.gaps[g] = r.contour[gk[c]];
    r.gap_confidence[g] = static_cast<float>(std::min(1.0, gdepth[c] / (0.8 * R)));
  }

  // First finger width estimate, refined by the joint stage on the fingers' bands.
  r.finger_width = fw0;

  // Touching fingers leave only a shallow notch: extend such a gap along the line between them.
  if (options.touching_gap_depth > 0.0) {
    for (int g = 1; g < 4; ++g) {    // the thumb-index web is always open on a flat hand
      const int ga = g, gb = g + 1;  // fingers on either side
      const cv::Point2f ua = normalized(r.gaps[g] - r.tips[ga]),
                        ub = normalized(r.gaps[g] - r.tips[gb]);
      const double notch =
          std::min(cv::norm(r.gaps[g] - r.tips[ga]), cv::norm(r.gaps[g] - r.tips[gb]));
      const double chord_depth = gdepth[r.contour_reversed ? 3 - g : g];
      if (chord_depth >= options.touching_gap_depth * r.finger_width &&
          notch > 1.6 * r.finger_width)
        continue;
      const cv::Point2f dir = normalized(ua + ub);
      auto path = traceValley(grey, frame.hand_mask, r.gaps[g], dir, r.finger_width,
                              options.valley_max_length * r.finger_width);
      if (path.size() > 1) {
        r.gaps[g] = path.back();
        r.gap_extended[g] = true;
        r.gap_confidence[g] = 0.5f * r.gap_confidence[g] + 0.25f;
        r.split[g] = std::move(path);
      }
    }
  }

  // Handedness: which side of the middle finger's direction the thumb lies on.
  r.hand =
      handednessFromThumb(P, normalized(r.tips[2] - P), r.tips[0], frame_options.palm_faces_camera);
  r.valid = true;
  return r;
}

}  // namespace fj::core
