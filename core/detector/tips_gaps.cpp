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
  std::vector<double> turn(static_cast<std::size_t>(n), -1e9);
  for (int k = half; k + half < n; ++k) turn[k] = convex_sign * (theta[k + half] - theta[k - half]);
  const double min_turn = 100.0 * CV_PI / 180.0;
  struct Cand {
    int k;
    float score;
  };
  std::vector<Cand> cands;
  for (int k = half; k + half < n; ++k) {
    if (turn[k] < min_turn || r.excluded[k]) continue;
    if (cv::norm(r.contour[k] - P) < options.min_tip_distance * R) continue;
    bool is_max = true;
    for (int j = k - half; j <= k + half && is_max; ++j)
      if (turn[j] > turn[k] || (turn[j] == turn[k] && j < k)) is_max = false;
    if (!is_max) continue;
    bool near_excluded = false;
    for (int j = std::max(0, k - clear); j <= std::min(n - 1, k + clear) && !near_excluded; ++j)
      near_excluded = r.excluded[j] != 0;
    if (near_excluded) continue;
    // The apex: within the cap, the point furthest out along the cap's own axis (from the midpoint
    // of the cap's two ends through its middle).
    const cv::Point2f mid = 0.5f * (r.contour[k - half] + r.contour[k + half]);
    const cv::Point2f axis = normalized(r.contour[k] - mid);
    int apex = k;
    float best = -1e9f;
    for (int j = k - half / 2; j <= k + half / 2; ++j) {
      const float v = dot(r.contour[j] - mid, axis);
      if (v > best) best = v, apex = j;
    }
    cands.push_back({apex, static_cast<float>(turn[k])});
  }
  // A blunt fingertip can show two corners; neighbouring candidates with no concave stretch between
  // them (no notch to a touching neighbour) are one tip: its apex is the point furthest from the
  // chord across the combined cap.
  // One cap from two candidates: its apex is the point furthest from the chord across both.
  auto mergeCaps = [&](const Cand& first, const Cand& second) {
    const int a = std::max(0, first.k - half), b = std::min(n - 1, second.k + half);
    const cv::Point2f u = normalized(r.contour[b] - r.contour[a]);
    int apex = first.k;
    float best = -1e9f;
    for (int j = first.k; j <= second.k; ++j) {
      const float h = std::abs(cross(u, r.contour[j] - r.contour[a]));
      if (h > best) best = h, apex = j;
    }
    return Cand{apex, std::max(first.score, second.score)};
  };
  // Finger width: twice the inscribed radius on each candidate's own axis a little way in. A
  // finger with one free edge gives half its width there; inside fingers pressed together the
  // radius can be larger, so take a low quantile over the candidates. Tips of two fingers are at
  // least about a finger width apart even when the fingers touch; two corners of one pale or blunt
  // fingertip are closer.
  double w_tip = 0.45 * R;
  {
    std::vector<double> ws;
    for (const Cand& c : cands) {
      const cv::Point2f a = r.contour[std::max(0, c.k - half)],
                        b = r.contour[std::min(n - 1, c.k + half)];
      const cv::Point2f in = normalized(0.5f * (a + b) - r.contour[c.k]);
      const float chord = static_cast<float>(cv::norm(b - a));
      std::vector<float> v;
      for (float t = 0.6f * chord; t <= 1.2f * chord; t += 1.f)
        v.push_back(sampleBilinear(frame.distance, r.contour[c.k] + t * in));
      if (v.empty()) continue;
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
      if (v[v.size() / 2] > 0.f) ws.push_back(2.0 * v[v.size() / 2]);
    }
    if (ws.size() >= 2) {
      std::sort(ws.begin(), ws.end());
      w_tip = ws[ws.size() >= 4 ? 1 : 0];
    }
  }
  {
    const int w = std::max(2, static_cast<int>(0.08 * R));
    auto concaveBetween = [&](int a, int b) {
      for (int j = a; j <= b; ++j) {
        const int j0 = std::max(0, j - w), j1 = std::min(n - 1, j + w);
        if (convex_sign * (theta[j1] - theta[j0]) < -15.0 * CV_PI / 180.0) return true;
      }
      return false;
    };
    std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.k < b.k; });
    std::vector<Cand> merged;
    for (const Cand& c : cands) {
      const bool close =
          !merged.empty() && cv::norm(r.contour[c.k] - r.contour[merged.back().k]) < 0.7 * w_tip;
      if (!merged.empty() && c.k - merged.back().k < 4 * half &&
          (close || !concaveBetween(merged.back().k, c.k))) {
        merged.back() = mergeCaps(merged.back(), c);
      } else {
        merged.push_back(c);
      }
    }
    cands = std::move(merged);
  }
  for (const auto& c : cands) r.candidates.push_back(r.contour[c.k]);
  if (cands.size() < static_cast<std::size_t>(kFingerCount)) {
    r.reason = Reason::TooFewFingertips;
    return r;
  }
  if (cands.size() > static_cast<std::size_t>(kFingerCount)) {
    std::sort(cands.begin(), cands.end(),
              [](const Cand& a, const Cand& b) { return a.score > b.score; });
    cands.resize(kFingerCount);
  }
  std::sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.k < b.k; });

  // Gaps: the deepest edge point between neighbouring tips, measured from the chord between them.
  std::array<int, 4> gk{};
  std::array<double, 4> gdepth{};
  for (int g = 0; g < 4; ++g) {
    const cv::Point2f a = r.contour[cands[g].k], b = r.contour[cands[g + 1].k];
    cv::Point2f nrm = perp(normalized(b - a));
    if (dot(nrm, P - 0.5f * (a + b)) < 0) nrm = -nrm;
    double best = -1e9;
    for (int k = cands[g].k + 1; k < cands[g + 1].k; ++k) {
      const double depth = dot(r.contour[k] - a, nrm);
      if (depth > best) best = depth, gk[g] = k;
    }
    gdepth[g] = best;
    if (best <= 0.0) {
      r.reason = Reason::GapNotFound;
      return r;
    }
  }

  // The thumb is the end tip set furthest apart from its neighbour (the widest angle at the palm
  // centre) with the deepest gap: the thumb-index web reaches much nearer the palm than
  // ring-little.
  auto angleAt = [&](int i, int j) {
    const cv::Point2f a = normalized(r.contour[cands[i].k] - P),
                      b = normalized(r.contour[cands[j].k] - P);
    return std::acos(std::clamp(dot(a, b), -1.f, 1.f)) + 1e-3f;
  };
  const double gap_first = cv::norm(r.contour[gk[0]] - P) + 1e-3,
               gap_last = cv::norm(r.contour[gk[3]] - P) + 1e-3;
  const double score = std::log(angleAt(0, 1) / angleAt(3, 4)) + std::log(gap_last / gap_first);
  r.thumb_confidence = 1.0 - std::exp(-2.0 * std::abs(score));
  const bool thumb_first = score > 0.0;
  r.contour_reversed = !thumb_first;
  for (int f = 0; f < kFingerCount; ++f) {
    const int c = thumb_first ? f : kFingerCount - 1 - f;
    r.tip_at[f] = cands[c].k;
    r.tips[f] = r.contour[cands[c].k];
    r.tip_confidence[f] = static_cast<float>(std::min(1.0, cands[c].score / CV_PI));
  }
  for (int g = 0; g < 4; ++g) {
    const int c = thumb_first ? g : 3 - g;
    r.gap_at[g] = gk[c];
    r.gaps[g] = r.contour[gk[c]];
    r.gap_confidence[g] = static_cast<float>(std::min(1.0, gdepth[c] / (0.8 * R)));
  }

  // First finger width estimate: twice the inscribed radius on each long finger's centre, about a
  // third of the way from its tip to its gaps (median over the four).
  std::vector<double> widths;
  for (int f = 1; f < kFingerCount; ++f) {
    const cv::Point2f tip = r.tips[f];
    const cv::Point2f base =
        f == 4 ? r.gaps[3] : (f == 1 ? r.gaps[1] : 0.5f * (r.gaps[f - 1] + r.gaps[f]));
    const cv::Point2f dir = normalized(base - tip);
    const float len = static_cast<float>(cv::norm(base - tip));
    const cv::Point2f q = perp(dir);
    float best = 0.f;
    for (float s = 0.25f * len; s <= 0.5f * len; s += 1.f)
      for (float t = -0.2f * len; t <= 0.2f * len; t += 1.f)
        best = std::max(best, sampleBilinear(frame.distance, tip + s * dir + t * q));
    if (best > 0.f) widths.push_back(2.0 * best);
  }
  if (widths.empty()) {
    r.reason = Reason::FingerWidthImplausible;
    return r;
  }
  std::nth_element(widths.begin(), widths.begin() + static_cast<std::ptrdiff_t>(widths.size() / 2),
                   widths.end());
  r.finger_width = widths[widths.size() / 2];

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
