#include "synth/height_field.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "synth/noise.h"

namespace fj::core {
namespace {

constexpr float kMaxSlope = 14.0f;
constexpr float kOutside = -1000.0f;

struct Grid {
  HeightField& f;
  cv::Mat top;  // CV_32F raw height of the topmost part (decides the part id)
  double band_mm = 0.7;

  // Cell index range covering the local box [lo, hi]; false when it misses the grid.
  bool range(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int& c0, int& c1, int& r0,
             int& r1) const {
    c0 = std::max(0, static_cast<int>(std::floor((lo.x() - f.origin.x()) / f.cell_mm)));
    r0 = std::max(0, static_cast<int>(std::floor((lo.y() - f.origin.y()) / f.cell_mm)));
    c1 = std::min(f.cols() - 1, static_cast<int>(std::ceil((hi.x() - f.origin.x()) / f.cell_mm)));
    r1 = std::min(f.rows() - 1, static_cast<int>(std::ceil((hi.y() - f.origin.y()) / f.cell_mm)));
    return c0 <= c1 && r0 <= r1;
  }

  // Smooth union (polynomial smooth max with radius k) of a new part into cell (r, c). `fp` is the
  // part's signed footprint distance (mm, positive inside); parts with fp < 0 only extend the
  // height beside the outline. `b` is the part's underside (0: it rests on the table); the union's
  // underside is the lowest.
  void add(int r, int c, float h, float gx, float gy, std::uint8_t id, float k, float fp,
           float b = 0.0f) {
    float& B = f.bottom.at<float>(r, c);
    B = std::min(B, b);
    float& F = f.footprint.at<float>(r, c);
    float& H = f.height.at<float>(r, c);
    cv::Vec2f& G = f.gradient.at<cv::Vec2f>(r, c);
    float& T = top.at<float>(r, c);
    const bool inside_new = fp >= 0.0f, inside_old = F >= 0.0f;
    F = std::max(F, fp);
    if (inside_old && !inside_new) return;  // an extension never changes a real surface
    if ((inside_new && !inside_old) || H <= 0.0f) {
      H = h;
      G = {gx, gy};
      T = h;
      f.part.at<std::uint8_t>(r, c) = id;
      return;
    }
    if (h > T) {
      T = h;
      f.part.at<std::uint8_t>(r, c) = id;
    }
    const float d = h - H;
    if (d >= k) {
      H = h;
      G = {gx, gy};
    } else if (d > -k) {
      const float w = 0.5f + 0.5f * d / k;  // weight of the new part
      H = H * (1.0f - w) + h * w + k * w * (1.0f - w);
      G = {G[0] * (1.0f - w) + gx * w, G[1] * (1.0f - w) + gy * w};
    }
  }
};

Eigen::Vector2d cellPos(const HeightField& f, int r, int c) {
  return f.origin + Eigen::Vector2d(c, r) * f.cell_mm;
}

void splatCapsule(Grid& g, const SynthCapsule& cap) {
  const Eigen::Vector2d A = cap.a.head<2>(), B = cap.b.head<2>();
  const double rmax = std::max(cap.ra, cap.rb) + g.band_mm;
  int c0, c1, r0, r1;
  if (!g.range(A.cwiseMin(B) - Eigen::Vector2d(rmax, rmax),
               A.cwiseMax(B) + Eigen::Vector2d(rmax, rmax), c0, c1, r0, r1))
    return;
  const Eigen::Vector2d AB = B - A;
  const double L2 = AB.squaredNorm();
  const float k = static_cast<float>(cap.blend_mm);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2d p = cellPos(g.f, r, c);
      const double t = L2 > 1e-12 ? std::clamp((p - A).dot(AB) / L2, 0.0, 1.0) : 0.0;
      const Eigen::Vector2d q = A + t * AB;
      const double rad = cap.ra + (cap.rb - cap.ra) * t;
      const Eigen::Vector2d dp = p - q;
      const double dist = dp.norm();
      const double fp = rad - dist;
      if (fp < -g.band_mm) continue;
      const double root = std::sqrt(std::max(0.0, rad * rad - dist * dist));
      const double z = cap.a.z() + (cap.b.z() - cap.a.z()) * t;
      const double denom = std::max(root, rad / kMaxSlope);
      // The underside: the lower half of the cross-section, resting on the table under the axis.
      const double bottom = std::max(0.0, z - root);
      g.add(r, c, static_cast<float>(z + root), static_cast<float>(-dp.x() / denom),
            static_cast<float>(-dp.y() / denom), cap.part, k, static_cast<float>(fp),
            static_cast<float>(bottom));
    }
  }
}

// Quarter-circle edge profile: 0 at the boundary, 1 at `radius` inside. Returns E and dE/dd.
void edgeProfile(double d, double radius, double& e, double& de) {
  if (d >= radius) {
    e = 1.0;
    de = 0.0;
    return;
  }
  const double u = 1.0 - d / radius;
  e = std::sqrt(std::max(0.0, 1.0 - u * u));
  de = u / (radius * std::max(e, 0.06));
}

void splatPalm(Grid& g, const SynthPalm& palm) {
  const auto& poly = palm.polygon;
  const std::size_t n = poly.size();
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : poly) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  std::vector<Eigen::Vector2d> normal(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % n] - poly[i];
    normal[i] = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward for counter-clockwise
  }
  int c0, c1, r0, r1;
  if (!g.range(lo, hi, c0, c1, r0, r1)) return;
  const float k = static_cast<float>(palm.blend_mm);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2d p = cellPos(g.f, r, c);
      double m = -1e9;
      std::size_t best = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const double e = normal[i].dot(p - poly[i]);
        if (e > m) {
          m = e;
          best = i;
        }
      }
      if (m >= 0.0) continue;
      const double d_in = -m;
      const double ty = std::clamp(p.y() / palm.knuckle_y, 0.0, 1.0);
      const double base = palm.height_wrist + (palm.height_knuckles - palm.height_wrist) * ty;
      const double dbase = (p.y() > 0.0 && p.y() < palm.knuckle_y)
                               ? (palm.height_knuckles - palm.height_wrist) / palm.knuckle_y
                               : 0.0;
      const double xr = (p.x() - palm.centre_x) / palm.half_width;
      const double lateral = 1.0 - palm.dome * xr * xr;
      const double dome = base * lateral;
      const double ddx = base * (-2.0 * palm.dome * xr / palm.half_width);
      const double ddy = dbase * lateral;
      double e, de;
      edgeProfile(d_in, palm.edge_radius, e, de);
      const double gx = e * ddx - dome * de * normal[best].x();
      const double gy = e * ddy - dome * de * normal[best].y();
      const double gn = std::hypot(gx, gy);
      const double s = gn > kMaxSlope ? kMaxSlope / gn : 1.0;
      g.add(r, c, static_cast<float>(dome * e), static_cast<float>(gx * s),
            static_cast<float>(gy * s), part::kPalm, k, static_cast<float>(d_in));
    }
  }
}

// Where p lies relative to a limb's centre line. `side` (+ on the left of the segment direction)
// comes from the nearest segment with the first segment continued backwards and the last one
// forwards (the web's side tests); distance, axis height, radius and direction away from the axis
// come from the nearest point of the polyline itself, so that they are continuous.
struct LimbPoint {
  double side = 0.0;  // signed distance from the (continued) centre line, mm
  double dist = 1e9, z = 0.0, radius = 0.0;
  Eigen::Vector2d away = Eigen::Vector2d::Zero();  // unit, from the axis towards p
};

LimbPoint nearestOnLimb(const SynthLimb& limb, const Eigen::Vector2d& p) {
  LimbPoint best;
  double best_side_d = 1e18;
  for (std::size_t k = 0; k + 1 < limb.axis.size(); ++k) {
    const Eigen::Vector2d a = limb.axis[k].head<2>(), b = limb.axis[k + 1].head<2>();
    const Eigen::Vector2d ab = b - a;
    const double L2 = std::max(ab.squaredNorm(), 1e-12);
    const double t = (p - a).dot(ab) / L2;
    double te = t;
    if (k > 0) te = std::max(te, 0.0);
    if (k + 2 < limb.axis.size()) te = std::min(te, 1.0);
    const double de = (p - (a + te * ab)).squaredNorm();
    if (de < best_side_d) {
      best_side_d = de;
      best.side = (-ab.y() * (p.x() - a.x()) + ab.x() * (p.y() - a.y())) / std::sqrt(L2);
    }
    const double tc = std::clamp(t, 0.0, 1.0);
    const Eigen::Vector2d q = a + tc * ab;
    const double d = (p - q).norm();
    if (d < best.dist) {
      best.dist = d;
      best.away = d > 1e-9 ? Eigen::Vector2d((p - q) / d) : Eigen::Vector2d::Zero();
      best.z = limb.axis[k].z() + (limb.axis[k + 1].z() - limb.axis[k].z()) * tc;
      best.radius = limb.radii[k] + (limb.radii[k + 1] - limb.radii[k]) * tc;
    }
  }
  return best;
}

void splatWeb(Grid& g, const SynthWeb& web) {
  // Bounding box: the free edge grown by the reach (the web lies within `reach` behind it).
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : web.edge) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  lo -= Eigen::Vector2d(web.reach, web.reach);
  hi += Eigen::Vector2d(web.reach, web.reach);
  int c0, c1, r0, r1;
  if (!g.range(lo, hi, c0, c1, r0, r1)) return;
  // Which side of each limb the other limb lies on.
  const Eigen::Vector2d mid_a = web.limb_a.axis.front().head<2>();
  const Eigen::Vector2d mid_b = web.limb_b.axis[web.limb_b.axis.size() / 2].head<2>();
  const double sa = nearestOnLimb(web.limb_a, mid_b).side > 0 ? 1.0 : -1.0;
  const double sb = nearestOnLimb(web.limb_b, mid_a).side > 0 ? 1.0 : -1.0;
  const float k = static_cast<float>(web.blend_mm);
  const std::size_t ne = web.edge.size();
  // The edge's frame: s along the digits (towards their tips), u across from the edge's first to
  // its last point; the curve as s(u).
  const Eigen::Vector2d es = web.e_s.normalized();
  Eigen::Vector2d eu(es.y(), -es.x());
  if (eu.dot(web.edge.back() - web.edge.front()) < 0) eu = -eu;
  std::vector<double> edge_u(ne), edge_s(ne);
  for (std::size_t i = 0; i < ne; ++i) {
    edge_u[i] = (web.edge[i] - web.edge.front()).dot(eu);
    edge_s[i] = (web.edge[i] - web.edge.front()).dot(es);
    if (i > 0) edge_u[i] = std::max(edge_u[i], edge_u[i - 1] + 1e-9);
  }
  const double edge_s_min = *std::min_element(edge_s.begin(), edge_s.end());
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2d p = cellPos(g.f, r, c);
      // The point is behind the edge (on its proximal side) when it lies below the curve
      // s = S(u) in the edge's frame, the curve being continued level beyond its ends.
      const double pu = (p - web.edge.front()).dot(eu), ps = (p - web.edge.front()).dot(es);
      double curve_s = 0.0;
      if (pu <= 0.0) {
        curve_s = 0.0;
      } else if (pu >= edge_u.back()) {
        curve_s = edge_s.back();
      } else {
        const std::size_t i = static_cast<std::size_t>(
            std::upper_bound(edge_u.begin(), edge_u.end(), pu) - edge_u.begin());
        const double t = (pu - edge_u[i - 1]) / std::max(edge_u[i] - edge_u[i - 1], 1e-12);
        curve_s = edge_s[i - 1] + (edge_s[i] - edge_s[i - 1]) * t;
      }
      // Behind the free edge (its proximal side) and within reach only.
      if (ps >= curve_s || ps < edge_s_min - web.reach) continue;
      const LimbPoint la = nearestOnLimb(web.limb_a, p);
      if (sa * la.side <= 0.0) continue;
      const LimbPoint lb = nearestOnLimb(web.limb_b, p);
      if (sb * lb.side <= 0.0) continue;
      // Distance to the free edge and its gradient.
      double best = 1e18;
      Eigen::Vector2d grad_d(0, 0);
      for (std::size_t i = 0; i + 1 < ne; ++i) {
        const Eigen::Vector2d a = web.edge[i], b = web.edge[i + 1];
        const Eigen::Vector2d ab = b - a;
        const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
        const Eigen::Vector2d q = a + t * ab;
        const double d2 = (p - q).squaredNorm();
        if (d2 < best) {
          best = d2;
          const double d = std::sqrt(d2);
          grad_d = d > 1e-9 ? Eigen::Vector2d((p - q) / d) : Eigen::Vector2d(-es);
        }
      }
      const double dist = std::sqrt(best);
      if (dist <= 0.0 || dist > web.reach) continue;
      const double ramp = std::clamp(dist / web.ramp, 0.0, 1.0);
      const double sm = ramp * ramp * (3.0 - 2.0 * ramp);
      const double base = web.h_edge + (web.h_base - web.h_edge) * sm;
      const double dbase = (ramp > 0.0 && ramp < 1.0)
                               ? (web.h_base - web.h_edge) * 6.0 * ramp * (1.0 - ramp) / web.ramp
                               : 0.0;
      double e, de;
      edgeProfile(dist, web.edge_radius, e, de);
      double h = base * e;
      Eigen::Vector2d grad = (dbase * e + base * de) * grad_d;
      // Near a digit the skin stays a little below the digit's top (its axis height plus radius),
      // so that the smooth union shapes the fold where the web meets the digit's side and the
      // web's cut along the digit's centre line stays hidden under the digit. The bound is level
      // up to 1.5 radii from the axis and rises steeply beyond.
      for (const LimbPoint* lp : {&la, &lb}) {
        const double over = std::max(0.0, lp->dist - 1.5 * lp->radius);
        const double bound = lp->z + lp->radius - 1.0 + 2.0 * over;
        if (h > bound) {
          h = bound;
          grad = over > 0.0 ? Eigen::Vector2d(2.0 * lp->away) : Eigen::Vector2d(0.0, 0.0);
        }
      }
      // ... and out towards its proximal reach, where the palm has taken over.
      {
        const double x = std::clamp((dist - 0.6 * web.reach) / (0.4 * web.reach), 0.0, 1.0);
        const double fade = 1.0 - x * x * (3.0 - 2.0 * x);
        h *= fade;
        grad *= fade;
      }
      // Fade the skin out towards the digits' centre lines, where the web is cut: there it lies
      // well below the digit (or the palm), so the smooth union stays continuous across the cut.
      for (const LimbPoint* lp : {&la, &lb}) {
        const double x = std::clamp(std::abs(lp->side) / (0.6 * lp->radius), 0.0, 1.0);
        const double fade = x * x * (3.0 - 2.0 * x);
        h *= fade;
        grad *= fade;
      }
      const double gn = grad.norm();
      if (gn > kMaxSlope) grad *= kMaxSlope / gn;
      g.add(r, c, static_cast<float>(h), static_cast<float>(grad.x()), static_cast<float>(grad.y()),
            part::kWeb, k, static_cast<float>(dist));
    }
  }
}

// Forearm cross-section at axial position s (mm proximal of the wrist): half width a and axis
// height b with their derivatives along s.
void forearmSection(const SynthForearm& fa, double s, double& a, double& b, double& da,
                    double& db) {
  if (s < 0.0) {
    const double x = s / fa.cap;
    const double f = std::sqrt(std::max(1e-6, 1.0 - x * x));
    const double df = -x / (f * fa.cap);
    a = fa.a0 * (0.35 + 0.65 * f);
    b = fa.b0 * f;
    da = fa.a0 * 0.65 * df;
    db = fa.b0 * df;
    return;
  }
  const double t = std::clamp(s / 150.0, 0.0, 1.0);
  const double sm = t * t * (3.0 - 2.0 * t);
  const double dsm = (t > 0.0 && t < 1.0) ? 6.0 * t * (1.0 - t) / 150.0 : 0.0;
  a = fa.a0 + (fa.a1 - fa.a0) * sm;
  b = fa.b0 + (fa.b1 - fa.b0) * sm;
  da = (fa.a1 - fa.a0) * dsm;
  db = (fa.b1 - fa.b0) * dsm;
}

void splatForearm(Grid& g, const SynthForearm& fa) {
  const Eigen::Vector2d perp(-fa.dir.y(), fa.dir.x());
  const double w = fa.a1 + fa.sleeve_thickness + 2.0;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (double s : {-fa.cap, fa.length})
    for (double u : {-w, w}) {
      const Eigen::Vector2d q = fa.origin + s * fa.dir + u * perp;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
  int c0, c1, r0, r1;
  if (!g.range(lo, hi, c0, c1, r0, r1)) return;
  const float k = static_cast<float>(fa.blend_mm);
  const double two_pi = 2.0 * std::numbers::pi;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const Eigen::Vector2d q = cellPos(g.f, r, c) - fa.origin;
      const double s = q.dot(fa.dir), u = q.dot(perp);
      if (s < -fa.cap || s > fa.length) continue;
      double a, b, da, db;
      forearmSection(fa, s, a, b, da, db);
      const bool sleeve =
          fa.sleeve && s > fa.sleeve_start + fa.cuff_wave * std::sin(u * 0.11 + fa.fold_phase);
      if (sleeve) {
        a += fa.sleeve_thickness;
        b += 0.5 * fa.sleeve_thickness;
      }
      const double fp = a - std::abs(u);
      if (fp < -g.band_mm || b <= 0.0) continue;
      const double x = std::min(std::abs(u) / a, 1.0);
      const double cc = std::sqrt(std::max(0.0, 1.0 - x * x));
      double h = b + b * cc;
      const double ccs = std::max(cc, 1.0 / kMaxSlope);
      double gu = -b * (u / (a * a)) / ccs;
      double gs = db * (1.0 + cc) + b * (x * x / a) * da / ccs;
      if (sleeve) {
        const double ph1 = two_pi * s / fa.fold_wavelength + fa.fold_phase;
        const double ph2 = two_pi * (s * 0.43 + u * 0.31) / fa.fold_wavelength;
        h += fa.fold_amplitude * cc * (0.6 * std::sin(ph1) + 0.4 * std::sin(ph2));
        gs += fa.fold_amplitude * cc *
              (0.6 * std::cos(ph1) * two_pi / fa.fold_wavelength +
               0.4 * std::cos(ph2) * two_pi * 0.43 / fa.fold_wavelength);
        gu += fa.fold_amplitude * cc * 0.4 * std::cos(ph2) * two_pi * 0.31 / fa.fold_wavelength;
      }
      Eigen::Vector2d grad = gs * fa.dir + gu * perp;
      const double gn = grad.norm();
      if (gn > kMaxSlope) grad *= kMaxSlope / gn;
      g.add(r, c, static_cast<float>(h), static_cast<float>(grad.x()), static_cast<float>(grad.y()),
            sleeve ? part::kSleeve : part::kForearm, k, static_cast<float>(fp),
            static_cast<float>(b - b * cc));
    }
  }
}

// Knuckle bumps: added to the surface where it is high (the back of the hand), not at its sides.
void addBump(Grid& g, const SynthBump& b) {
  const double reach = 3.0 * std::max(b.sigma_along, b.sigma_across);
  int c0, c1, r0, r1;
  if (!g.range(b.centre - Eigen::Vector2d(reach, reach), b.centre + Eigen::Vector2d(reach, reach),
               c0, c1, r0, r1))
    return;
  const Eigen::Vector2d across(-b.dir.y(), b.dir.x());
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      if (g.f.footprint.at<float>(r, c) < 0.0f) continue;
      float& H = g.f.height.at<float>(r, c);
      const Eigen::Vector2d q = cellPos(g.f, r, c) - b.centre;
      const double ta = q.dot(b.dir) / b.sigma_along, tc = q.dot(across) / b.sigma_across;
      const double e2 = ta * ta + tc * tc;
      if (e2 > 9.0) continue;
      const double fade = std::clamp((H - 12.0) / 6.0, 0.0, 1.0);
      const double v = b.amplitude * std::exp(-e2) * fade;
      const Eigen::Vector2d grad =
          v * (-2.0) * (ta / b.sigma_along * b.dir + tc / b.sigma_across * across);
      H += static_cast<float>(v);
      cv::Vec2f& G = g.f.gradient.at<cv::Vec2f>(r, c);
      G[0] += static_cast<float>(grad.x());
      G[1] += static_cast<float>(grad.y());
    }
  }
}

// Position of p relative to a digit's centre line: arc length from the base joint, signed lateral
// offset (+90 deg side of the segment) and the segment.
struct DigitCoords {
  double s = 0.0, lateral = 0.0, radius = 1.0, end_s = 0.0;
  int segment = 0;
  Eigen::Vector2d dir = Eigen::Vector2d::UnitY();
};

DigitCoords digitCoords(const SynthFinger& f, const Eigen::Vector2d& p) {
  DigitCoords best;
  double best_d = 1e18, acc = 0.0;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d A = f.joints[k].head<2>(), B = f.joints[k + 1].head<2>();
    const Eigen::Vector2d AB = B - A;
    const double L = AB.norm();
    const Eigen::Vector2d d = AB / std::max(L, 1e-9);
    // The last segment runs on to the fingertip, the first back into the hand.
    const double t = std::clamp((p - A).dot(d), k == 0 ? -30.0 : 0.0, k == 2 ? L + 30.0 : L);
    const Eigen::Vector2d q = A + t * d;
    const double dist = (p - q).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best.s = acc + t;
      best.lateral = -d.y() * (p.x() - q.x()) + d.x() * (p.y() - q.y());
      const double tt = std::clamp(t / std::max(L, 1e-9), 0.0, 1.0);
      best.radius = f.radii[k] + (f.radii[k + 1] - f.radii[k]) * tt;
      best.segment = k;
      best.dir = d;
    }
    acc += L;
  }
  best.end_s = acc;
  return best;
}

double jointArc(const SynthFinger& f, int joint) {
  double acc = 0.0;
  for (int k = 0; k < joint; ++k) acc += (f.joints[k + 1] - f.joints[k]).head<2>().norm();
  return acc;
}

void decorate(HeightField& f, const HandModel& hand) {
  const HandAppearance& look = hand.look;
  const ValueNoise mottle(look.texture_seed, 9.0), fine(look.texture_seed + 1, 1.6),
      knit(look.texture_seed + 2, 0.7);
  const cv::Vec3f skin = look.skin_bgr;
  const cv::Vec3f nail_base = skin * 0.55f + cv::Vec3f(190, 180, 232) * 0.45f;
  const cv::Vec3f free_edge(222, 232, 242);
  const double w = hand.finger_width_mm / 16.8;
  std::array<double, kFingerCount> pip_s{}, dip_s{}, mcp_s{};
  for (int i = 0; i < kFingerCount; ++i) {
    mcp_s[i] = jointArc(hand.fingers[i], i == 0 ? 1 : 0);
    pip_s[i] = jointArc(hand.fingers[i], i == 0 ? 2 : 1);
    dip_s[i] = jointArc(hand.fingers[i], 2);
  }
  for (int r = 0; r < f.rows(); ++r) {
    const float* H = f.height.ptr<float>(r);
    const std::uint8_t* P = f.part.ptr<std::uint8_t>(r);
    cv::Vec3f* A = f.albedo.ptr<cv::Vec3f>(r);
    float* G = f.gloss.ptr<float>(r);
    for (int c = 0; c < f.cols(); ++c) {
      if (H[c] <= 0.0f) continue;
      const Eigen::Vector2d p = cellPos(f, r, c);
      const std::uint8_t id = P[c];
      const float fn = fine.at(p.x(), p.y());
      if (id == part::kSleeve) {
        A[c] = hand.forearm.sleeve_bgr * (1.0f + 0.07f * knit.at(p.x(), p.y()) + 0.04f * fn);
        G[c] = 0.0f;
        continue;
      }
      const float m = 1.0f + 0.045f * mottle.at(p.x(), p.y()) + 0.02f * fn;
      cv::Vec3f col = skin * m;
      float gloss = 0.07f;
      // Reddish skin over the knuckles.
      double red = 0.0;
      for (const SynthBump& b : hand.knuckles) {
        const double d2 = (p - b.centre).squaredNorm() / (49.0 * w * w);
        if (d2 < 6.0) red = std::max(red, 0.6 * std::exp(-d2));
      }
      const int fi = part::fingerOf(id);
      if (fi >= 0) {
        const SynthFinger& fg = hand.fingers[fi];
        const DigitCoords dc = digitCoords(fg, p);
        const double rad = std::max(dc.radius, 1.0);
        const double theta = std::asin(std::clamp(dc.lateral / rad, -1.0, 1.0));
        const double fade = std::max(0.0, 1.0 - std::abs(theta) / 1.25);
        // Knuckle redness and creases at PIP and DIP (thumb: IP, and faint at the MCP).
        const double dp = dc.s - pip_s[fi];
        const double rk = (dp * dp + dc.lateral * dc.lateral) / (1.2 * rad * rad);
        if (rk < 6.0) red = std::max(red, 0.8 * std::exp(-rk));
        double crease = 0.0;
        auto lines = [&](double centre, std::initializer_list<double> offsets, double width,
                         double weight) {
          if (std::abs(dc.s - centre) > 4.0 * w) return;
          for (double off : offsets) {
            const double pos = centre + off * w + 0.075 * theta * theta * rad;
            const double d = (dc.s - pos) / (width * w);
            if (d * d < 9.0) crease = std::max(crease, weight * std::exp(-d * d));
          }
        };
        if (fi == 0) {
          lines(pip_s[0], {-1.2, 0.0, 1.3}, 0.32, 1.0);
          lines(mcp_s[0], {-1.0, 1.0}, 0.35, 0.5);
        } else {
          lines(pip_s[fi], {-2.2, -1.0, 0.3, 1.5}, 0.33, 1.0);
          lines(dip_s[fi], {-0.8, 0.6}, 0.3, 0.75);
        }
        col *= static_cast<float>(1.0 - look.crease_strength * crease * fade);
        // Nail on the distal phalanx.
        if (dc.segment == 2) {
          const double tip_s = dc.end_s + fg.radii[3];
          const double a_t = tip_s - dc.s;  // distance back from the fingertip
          const double len = 0.56 * fg.distal_length;
          const double a_c = 1.6 * w + 0.5 * len;
          double loc_r = rad;
          if (dc.s > dc.end_s) {
            const double ds = dc.s - dc.end_s;
            loc_r = std::sqrt(std::max(0.05, fg.radii[3] * fg.radii[3] - ds * ds));
          }
          const double th = std::asin(std::clamp(dc.lateral / std::max(loc_r, 0.5), -1.0, 1.0));
          const Eigen::Vector2d left(-dc.dir.y(), dc.dir.x());
          const double roll = fg.nail_side.dot(left) >= 0.0 ? fg.nail_roll : -fg.nail_roll;
          const double ua = (a_t - a_c) / (0.5 * len), ut = (th - roll) / 0.85;
          const double ua2 = ua * ua, ut2 = ut * ut;
          const double se = std::sqrt(ua2 * ua2 * ua2 + ut2 * ut2 * ut2);  // rounded rectangle
          if (se < 1.0) {
            cv::Vec3f nail;
            if (look.nail_polish) {
              nail = look.polish_bgr;
              gloss = 0.75f;
            } else {
              const bool edge = a_t < 1.6 * w + 0.17 * len;
              nail = edge ? free_edge * (0.88f + 0.1f * static_cast<float>(look.skin_tone < 0.5))
                          : nail_base * 1.04f;
              gloss = 0.35f;
            }
            const double border = std::clamp((se - 0.72) / 0.28, 0.0, 1.0);
            const cv::Vec3f rim = col * 0.86f;
            col = nail * static_cast<float>(1.0 - border) + rim * static_cast<float>(border);
          }
        }
      } else if (id == part::kForearm) {
        col *= 0.985f;
      }
      if (red > 0.0) {
        const float t = static_cast<float>(0.07 * red);
        col =
            cv::Vec3f(col[0] * (1.0f - 1.3f * t), col[1] * (1.0f - t), col[2] * (1.0f + 0.3f * t));
      }
      A[c] = col;
      G[c] = gloss;
    }
  }
}

}  // namespace

HeightField buildHeightField(const HandModel& hand, const Eigen::Vector2d& lo,
                             const Eigen::Vector2d& hi, double cell_mm) {
  HeightField f;
  f.cell_mm = cell_mm;
  f.origin = lo + Eigen::Vector2d(0.5, 0.5) * cell_mm;
  const int cols = std::max(2, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_mm)));
  const int rows = std::max(2, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_mm)));
  f.height = cv::Mat::zeros(rows, cols, CV_32F);
  f.footprint = cv::Mat(rows, cols, CV_32F, cv::Scalar(kOutside));
  f.bottom = cv::Mat(rows, cols, CV_32F, cv::Scalar(-kOutside));
  f.gradient = cv::Mat::zeros(rows, cols, CV_32FC2);
  f.albedo = cv::Mat::zeros(rows, cols, CV_32FC3);
  f.gloss = cv::Mat::zeros(rows, cols, CV_32F);
  f.part = cv::Mat::zeros(rows, cols, CV_8U);
  Grid g{f, cv::Mat::zeros(rows, cols, CV_32F), (kHeightFieldBand + 0.5) * cell_mm};

  splatPalm(g, hand.palm);
  splatForearm(g, hand.forearm);
  for (const SynthWeb& web : hand.webs) splatWeb(g, web);
  for (const SynthCapsule& c : hand.capsules) splatCapsule(g, c);
  for (const SynthBump& b : hand.knuckles) addBump(g, b);
  decorate(f, hand);
  const cv::Mat planes[3] = {f.height, f.bottom, f.footprint};
  cv::merge(planes, 3, f.packed);

  // Conservative block maxima for skipping empty space in the ray caster.
  const int B = HeightField::kBlock;
  const int bc = (cols + B - 1) / B, br = (rows + B - 1) / B;
  cv::Mat bm = cv::Mat::zeros(br, bc, CV_32F);
  for (int r = 0; r < rows; ++r) {
    const float* H = f.height.ptr<float>(r);
    float* M = bm.ptr<float>(r / B);
    for (int c = 0; c < cols; ++c) M[c / B] = std::max(M[c / B], H[c]);
  }
  cv::dilate(bm, f.block_max, cv::Mat::ones(3, 3, CV_8U));
  double mx = 0.0;
  cv::minMaxLoc(f.height, nullptr, &mx);
  f.max_height = static_cast<float>(mx);
  return f;
}

float ShadowMap::at(double x, double y) const {
  const double fx = (x - origin.x()) / cell_mm, fy = (y - origin.y()) / cell_mm;
  if (!(fx >= 0.0 && fy >= 0.0)) return 1.0f;
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  if (x0 + 1 >= factor.cols || y0 + 1 >= factor.rows) return 1.0f;
  const float tx = static_cast<float>(fx - x0), ty = static_cast<float>(fy - y0);
  const float* a = factor.ptr<float>(y0) + x0;
  const float* b = factor.ptr<float>(y0 + 1) + x0;
  const float top = a[0] + (a[1] - a[0]) * tx, bot = b[0] + (b[1] - b[0]) * tx;
  return top + (bot - top) * ty;
}

ShadowMap buildShadowMap(const HeightField& field, const Eigen::Vector3d& light_local,
                         double shadow_strength, double ao_strength, double penumbra_mm) {
  ShadowMap sm;
  const double margin = 30.0;
  const int factor = std::max(1, static_cast<int>(std::lround(1.0 / field.cell_mm)));
  sm.cell_mm = factor * field.cell_mm;
  // Occupancy and mean height on the coarse grid.
  cv::Mat occ, mean_h, mask;
  cv::threshold(field.footprint, mask, 0.0, 1.0, cv::THRESH_BINARY);
  const cv::Size coarse((field.cols() + factor - 1) / factor, (field.rows() + factor - 1) / factor);
  cv::resize(mask, occ, coarse, 0, 0, cv::INTER_AREA);
  cv::Mat h_in = field.height.mul(mask);
  cv::resize(h_in, mean_h, coarse, 0, 0, cv::INTER_AREA);
  const int pad = static_cast<int>(std::ceil(margin / sm.cell_mm));
  cv::Mat occ_p;
  cv::copyMakeBorder(occ, occ_p, pad, pad, pad, pad, cv::BORDER_CONSTANT, 0.0);
  sm.origin = field.origin +
              Eigen::Vector2d(0.5 * (factor - 1), 0.5 * (factor - 1)) * field.cell_mm -
              Eigen::Vector2d(pad, pad) * sm.cell_mm;
  // Typical height of the shadow-casting silhouette: about half the mean height of the hand.
  const double total = cv::sum(occ)[0];
  const double mh = total > 0 ? cv::sum(mean_h)[0] / total : 0.0;
  const Eigen::Vector3d l = light_local.normalized();
  const double horiz = std::hypot(l.x(), l.y());
  const double tan_zenith = horiz / std::max(l.z(), 0.1);
  const double offset = 0.55 * mh * tan_zenith / sm.cell_mm;  // coarse cells
  const double ox = horiz > 1e-9 ? -l.x() / horiz * offset : 0.0;
  const double oy = horiz > 1e-9 ? -l.y() / horiz * offset : 0.0;
  cv::Mat cast;
  const cv::Matx23d shift(1, 0, ox, 0, 1, oy);
  cv::warpAffine(occ_p, cast, shift, occ_p.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0.0);
  cv::GaussianBlur(cast, cast, cv::Size(), std::max(0.5, penumbra_mm / sm.cell_mm));
  cv::Mat ao, contact;
  cv::GaussianBlur(occ_p, ao, cv::Size(), 5.0 / sm.cell_mm);
  cv::GaussianBlur(occ_p, contact, cv::Size(), 1.2 / sm.cell_mm);
  sm.factor = 1.0 - (shadow_strength * cast + ao_strength * ao + 0.5 * ao_strength * contact);
  cv::max(sm.factor, 0.15, sm.factor);
  cv::min(sm.factor, 1.0, sm.factor);
  return sm;
}

}  // namespace fj::core
