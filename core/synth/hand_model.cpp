#include "synth/hand_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fj::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Reference right hand (scale 1: middle MCP to wrist crease 85 mm, hand length 172.9 mm).
struct FingerRef {
  Eigen::Vector2d mcp;
  double proximal, middle, distal;  // mm, as seen from above (hand_model.h)
  std::array<double, 4> radii;      // at MCP, PIP, DIP, distal end of the axis, mm
};
const std::array<FingerRef, 4> kFingerRef = {{
    {{-25.5, 81.0}, 37.0, 22.4, 15.8, {9.5, 8.2, 7.1, 6.5}},  // index
    {{-7.0, 85.0}, 41.7, 26.3, 17.4, {9.6, 8.4, 7.3, 6.6}},   // middle
    {{11.0, 81.5}, 38.7, 24.9, 16.7, {9.0, 7.9, 6.9, 6.3}},   // ring
    {{27.5, 73.0}, 28.9, 17.1, 15.1, {8.0, 7.0, 6.2, 5.7}},   // little
}};
constexpr double kPad = 2.5;  // fingertip pad beyond the distal phalanx, mm
constexpr double kRefHandLength = 85.0 + 41.7 + 26.3 + 17.4 + kPad;
constexpr double kRefFingerWidth = 2.0 * 8.4;

Eigen::Vector2d dirOf(double angle_rad) {
  return {std::sin(angle_rad), std::cos(angle_rad)};
}
Eigen::Vector2d perpLeft(const Eigen::Vector2d& d) {
  return {-d.y(), d.x()};
}  // +90 deg

cv::Vec3f mix(const cv::Vec3f& a, const cv::Vec3f& b, double t) {
  return a * static_cast<float>(1.0 - t) + b * static_cast<float>(t);
}

// Skin albedo (BGR) along a pale .. dark brown scale.
cv::Vec3f skinColour(double tone) {
  static const std::array<cv::Vec3f, 6> rgb = {cv::Vec3f{241, 208, 190}, cv::Vec3f{228, 186, 162},
                                               cv::Vec3f{206, 158, 127}, cv::Vec3f{172, 124, 92},
                                               cv::Vec3f{130, 88, 62},   cv::Vec3f{90, 60, 44}};
  const double x = std::clamp(tone, 0.0, 1.0) * (rgb.size() - 1);
  const int i = std::min(static_cast<int>(x), static_cast<int>(rgb.size()) - 2);
  const cv::Vec3f c = mix(rgb[i], rgb[i + 1], x - i);
  return {c[2], c[1], c[0]};
}

// A digit chain from its base joint with per-joint direction changes and lifts.
SynthFinger buildChain(const Eigen::Vector3d& base, double angle, const std::array<double, 3>& len,
                       const std::array<double, 4>& radii, const std::array<double, 2>& bends,
                       const std::array<double, 3>& heights) {
  SynthFinger f;
  f.radii = radii;
  f.joints[0] = base;
  double a = angle;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) a += bends[k - 1];
    const double dz = heights[k] - f.joints[k].z();
    const double horizontal = std::sqrt(std::max(1.0, len[k] * len[k] - dz * dz));
    const Eigen::Vector2d d = dirOf(a);
    f.joints[k + 1] = {f.joints[k].x() + horizontal * d.x(), f.joints[k].y() + horizontal * d.y(),
                       heights[k]};
  }
  const Eigen::Vector2d d = dirOf(a);
  f.tip = f.joints[3] + radii[3] * Eigen::Vector3d(d.x(), d.y(), 0.0);
  return f;
}

// Signed lateral offset of point p from the line (o, d), positive on the +90 deg side.
double sideOf(const Eigen::Vector2d& p, const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  return perpLeft(d).dot(p - o);
}

void mirror(Eigen::Vector2d& v) {
  v.x() = -v.x();
}
void mirror(Eigen::Vector3d& v) {
  v.x() = -v.x();
}

}  // namespace

int keypointFinger(int keypoint) {
  if (keypoint <= 0) return -1;
  if (keypoint <= 4) return 0;
  return 1 + (keypoint - 5) / 4;
}

std::string_view toString(HandSide side) {
  return side == HandSide::Left ? "left" : "right";
}

Eigen::Vector3d HandPose::toTable(const Eigen::Vector3d& p) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * p.x() - s * p.y() + x_mm, s * p.x() + c * p.y() + y_mm, p.z()};
}

Eigen::Vector3d HandPose::toLocal(const Eigen::Vector3d& p) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const double x = p.x() - x_mm, y = p.y() - y_mm;
  return {c * x + s * y, -s * x + c * y, p.z()};
}

Eigen::Vector3d HandPose::dirToLocal(const Eigen::Vector3d& d) const {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()};
}

HandModel sampleHand(Rng& rng, const HandOptions& o) {
  HandModel h;
  h.side = rng.bernoulli(o.left_probability) ? HandSide::Left : HandSide::Right;
  h.hand_length_mm = rng.uniform(o.min_hand_length_mm, o.max_hand_length_mm);
  const double s = h.hand_length_mm / kRefHandLength;
  h.finger_width_mm = std::clamp(kRefFingerWidth * s * rng.normal(1.0, 0.04), 15.0, 19.0);
  const double w = h.finger_width_mm / kRefFingerWidth;
  const double fw = h.finger_width_mm;

  // --- Long fingers: directions from the middle finger outwards.
  std::array<double, 4> angle{};
  angle[1] = rng.normal(0.0, 2.5) * kDeg;
  std::array<Eigen::Vector2d, 4> mcp;
  for (int i = 0; i < 4; ++i) mcp[i] = kFingerRef[i].mcp * s;
  auto len = [&](int i) {
    return std::array<double, 3>{kFingerRef[i].proximal * s, kFingerRef[i].middle * s,
                                 (kFingerRef[i].distal + kPad) * s - kFingerRef[i].radii[3] * w};
  };
  auto radii = [&](int i) {
    std::array<double, 4> r = kFingerRef[i].radii;
    for (double& v : r) v *= w;
    return r;
  };
  // Angle of finger `b` next to finger `a` (b on the +x side when `outward` > 0) so that their
  // sides touch at b's PIP.
  auto touchingAngle = [&](int a, int b) {
    const Eigen::Vector2d da = dirOf(angle[a]);
    const double target = radii(a)[1] + radii(b)[1] - 0.6 * w;
    const double sign = b > a ? -1.0 : 1.0;  // b on the -perpLeft side (+x) when b > a
    double lo = angle[a] - 15.0 * kDeg, hi = angle[a] + 15.0 * kDeg;
    for (int it = 0; it < 50; ++it) {
      const double mid = 0.5 * (lo + hi);
      const Eigen::Vector2d pip = mcp[b] + len(b)[0] * dirOf(mid);
      const double off = sign * sideOf(pip, mcp[a], da);  // grows as b turns away from a
      const bool too_far = off > target;
      // Turning b towards +x (larger angle) moves it away when b > a.
      if ((b > a) == too_far)
        hi = mid;
      else
        lo = mid;
    }
    return 0.5 * (lo + hi);
  };
  const std::array<std::pair<int, int>, 3> pairs = {{{1, 0}, {1, 2}, {2, 3}}};
  for (int k = 0; k < 3; ++k) {
    const auto [a, b] = pairs[k];
    const int gap =
        k == 0 ? idx(Gap::IndexMiddle) : (k == 1 ? idx(Gap::MiddleRing) : idx(Gap::RingLittle));
    h.touching[gap] = rng.bernoulli(o.touching_probability);
    if (h.touching[gap]) {
      angle[b] = touchingAngle(a, b);
    } else {
      const double spread = rng.uniform(0.0, o.max_spread_deg) * kDeg;
      angle[b] = angle[a] + (b > a ? spread : -spread);
    }
  }
  h.spread_deg = {(angle[1] - angle[0]) / kDeg, (angle[2] - angle[1]) / kDeg,
                  (angle[3] - angle[2]) / kDeg};

  for (int i = 0; i < 4; ++i) {
    const std::array<double, 4> r = radii(i);
    const bool touches = (i <= 1 && h.touching[idx(Gap::IndexMiddle)]) ||
                         ((i == 1 || i == 2) && h.touching[idx(Gap::MiddleRing)]) ||
                         (i >= 2 && h.touching[idx(Gap::RingLittle)]);
    const double bend_sd = touches ? 0.4 : 1.5;
    const std::array<double, 2> bends = {rng.normal(0.0, bend_sd) * kDeg,
                                         rng.normal(0.0, bend_sd) * kDeg};
    const double lift = rng.uniform(0.0, o.flexion_mm) * s;
    const std::array<double, 3> heights = {r[1] + lift, r[2] + lift * rng.uniform(0.2, 0.6), r[3]};
    SynthFinger f = buildChain({mcp[i].x(), mcp[i].y(), r[0]}, angle[i], len(i), r, bends, heights);
    f.distal_length = (kFingerRef[i].distal + kPad) * s;
    f.nail_roll = rng.normal(0.0, 6.0) * kDeg;
    f.nail_side = Eigen::Vector2d::UnitX();
    h.fingers[i + 1] = f;
  }

  // --- Thumb.
  // The thumb swings at its MCP: on the labelled hands the MCP lies at the same place below the
  // knuckles whether the thumb lies along the index or is spread wide (its median position varies
  // by less than 0.35 FW between thumbs within 25 degrees of the middle finger and thumbs beyond
  // 40), so the metacarpal keeps its direction and the proximal phalanx takes the abduction.
  h.thumb_abduction_deg = rng.uniform(10.0, 56.0);
  {
    const double prox_angle = angle[0] - h.thumb_abduction_deg * kDeg;
    const double meta_angle = angle[0] - rng.uniform(45.0, 54.0) * kDeg;
    // Seen from above the thumb shows its depth, not its breadth: about 1.15 finger widths at the
    // IP, as on the labelled photos.
    const std::array<double, 4> r = {12.0 * w, 10.0 * w, 9.5 * w, 8.4 * w};
    // The metacarpal as far as it shows beside the palm, from a base that puts the thumb's MCP
    // where the labelled hands have it: a median 1.52 FW below the line through the index and
    // little MCPs and 0.77 FW out beyond the index MCP (the anatomical 45 mm metacarpal from the
    // trapezium put it at 2.44 and 1.74 FW, about 1 FW further out and lower).
    const std::array<double, 3> lens = {40.0 * s, 22.8 * s, (20.7 + kPad) * s - r[3]};
    const Eigen::Vector3d cmc(-9.5 * s, 35.5 * s, 11.5 * w);
    const std::array<double, 2> bends = {prox_angle - meta_angle, rng.uniform(2.0, 12.0) * kDeg};
    const std::array<double, 3> heights = {r[1], r[2] + rng.uniform(0.0, 1.5) * s, r[3]};
    SynthFinger f = buildChain(cmc, meta_angle, lens, r, bends, heights);
    f.distal_length = (20.7 + kPad) * s;
    // The thumb lies on its side: its nail faces partly up, rolled away from the index.
    f.nail_roll = rng.uniform(35.0, 65.0) * kDeg;
    const Eigen::Vector2d d = (f.joints[3] - f.joints[2]).head<2>().normalized();
    f.nail_side = -perpLeft(d);  // the -x / radial side for a right hand
    if (f.nail_side.x() > 0.0) f.nail_side = -f.nail_side;
    h.fingers[0] = f;
  }

  // --- Capsules.
  for (int fi = 0; fi < kFingerCount; ++fi) {
    const SynthFinger& f = h.fingers[fi];
    for (int k = 0; k < 3; ++k) {
      SynthCapsule c;
      c.a = f.joints[k];
      c.b = f.joints[k + 1];
      c.ra = f.radii[k];
      c.rb = f.radii[k + 1];
      c.part = part::finger(fi, k);
      c.blend_mm = k == 0 ? (fi == 0 ? 6.0 : 4.5) : (k == 1 && fi == 0 ? 4.5 : 2.2);
      h.capsules.push_back(c);
    }
  }
  // Knuckles: the metacarpal heads under the skin, bumps on the back of the hand.
  for (int i = 1; i < kFingerCount; ++i) {
    const SynthFinger& f = h.fingers[i];
    SynthBump b;
    b.dir = (f.joints[1] - f.joints[0]).head<2>().normalized();
    b.centre = f.joints[0].head<2>() - 3.0 * w * b.dir;
    b.amplitude = rng.uniform(1.4, 2.6) * w * (i == 4 ? 0.7 : 1.0);
    b.sigma_along = 8.0 * w;
    b.sigma_across = 6.0 * w * (i == 4 ? 0.85 : 1.0);
    h.knuckles.push_back(b);
  }

  // --- Palm polygon (counter-clockwise), reference right hand scaled.
  {
    const std::vector<Eigen::Vector2d> ref = {
        {-26.0, -22.0}, {26.0, -22.0}, {35.0, 30.0},  {37.5, 58.0},  {36.0, 72.0},  {28.0, 80.0},
        {11.0, 88.0},   {-7.0, 91.0},  {-25.5, 87.0}, {-34.0, 80.0}, {-36.0, 62.0}, {-34.0, 35.0}};
    for (const auto& p : ref)
      h.palm.polygon.emplace_back(p.x() * s * (0.55 + 0.45 * w / s), p.y() * s);
    h.palm.height_wrist = 26.5 * w;
    h.palm.height_knuckles = 22.0 * w;
    h.palm.knuckle_y = 85.0 * s;
    h.palm.half_width = 40.0 * s;
    h.palm.centre_x = 2.0 * s;
    h.palm.edge_radius = 12.0 * w;
  }

  // --- Webs.
  // The free edge: two quadratic Beziers, a -> apex and apex -> b, meeting at the apex with a
  // tangent along a -> b (the bottom of the U), as a polyline. The apex is kept at least 1.5 mm
  // behind the chord a-b so that the curve is a U.
  auto uCurve = [](Eigen::Vector2d a, Eigen::Vector2d apex, Eigen::Vector2d b,
                   const Eigen::Vector2d& distal) {
    // The frame: e_s along the digits, e_u across from a to b (well defined even when the two
    // digits overlap and a, b come close or cross).
    Eigen::Vector2d es = distal.normalized();
    Eigen::Vector2d eu(es.y(), -es.x());
    if (eu.dot(b - a) < 0) eu = -eu;
    auto across = [&](const Eigen::Vector2d& p) { return (p - apex).dot(eu); };
    if (across(a) > -1.0) a += eu * (-1.0 - across(a));
    if (across(b) < 1.0) b += eu * (1.0 - across(b));
    const double behind = std::min((a - apex).dot(es), (b - apex).dot(es));
    if (behind < 1.5) apex -= es * (1.5 - behind);
    const double ua = (a - apex).dot(eu), ub = (b - apex).dot(eu);
    const Eigen::Vector2d c1 = apex + eu * (0.5 * ua), c2 = apex + eu * (0.5 * ub);
    std::vector<Eigen::Vector2d> pts;
    for (int i = 0; i <= 12; ++i) {
      const double t = i / 12.0;
      pts.push_back((1 - t) * (1 - t) * a + 2 * t * (1 - t) * c1 + t * t * apex);
    }
    for (int i = 1; i <= 12; ++i) {
      const double t = i / 12.0;
      pts.push_back((1 - t) * (1 - t) * apex + 2 * t * (1 - t) * c2 + t * t * b);
    }
    return pts;
  };
  auto limbOf = [](const SynthFinger& f, int from, int to) {
    SynthLimb l;
    for (int k = from; k <= to; ++k) {
      l.axis.push_back(f.joints[k]);
      l.radii.push_back(f.radii[k]);
    }
    return l;
  };
  // Point on digit f's surface facing `towards`, `along` mm distal of joint k along segment k.
  auto sidePoint = [](const SynthFinger& f, int k, double along, const Eigen::Vector2d& towards) {
    const Eigen::Vector2d a = f.joints[k].head<2>(), b = f.joints[k + 1].head<2>();
    const Eigen::Vector2d d = (b - a).normalized();
    const double seg = (b - a).norm();
    const double t = std::clamp(along / seg, 0.0, 1.0);
    const Eigen::Vector2d q = a + d * (t * seg);
    Eigen::Vector2d n = perpLeft(d);
    if (n.dot(towards - q) < 0) n = -n;
    const double r = f.radii[k] + (f.radii[k + 1] - f.radii[k]) * t;
    return Eigen::Vector2d(q + n * r);
  };
  {
    // Thumb-index: the apex beside the index metacarpal head, a little proximal of it; the free
    // edge runs from the index's radial side to the thumb's proximal phalanx.
    const SynthFinger& ix = h.fingers[1];
    const SynthFinger& th = h.fingers[0];
    const Eigen::Vector2d di = (ix.joints[1] - ix.joints[0]).head<2>().normalized();
    const Eigen::Vector2d dt = (th.joints[2] - th.joints[1]).head<2>().normalized();
    const Eigen::Vector2d radial = perpLeft(di);  // -x side for a right hand
    SynthWeb& web = h.webs[idx(Gap::ThumbIndex)];
    web.apex = ix.joints[0].head<2>() + radial * (ix.radii[0] + rng.uniform(1.5, 4.0) * w) +
               di * (rng.uniform(-0.45, 0.1) * fw);
    web.e_s = (di + dt).normalized();
    const double along_i = (web.apex - ix.joints[0].head<2>()).dot(di) + rng.uniform(0.5, 0.9) * fw;
    const Eigen::Vector2d a = sidePoint(ix, 0, along_i, th.joints[1].head<2>());
    const double thumb_len = (th.joints[2] - th.joints[1]).head<2>().norm();
    const Eigen::Vector2d b =
        sidePoint(th, 1, rng.uniform(0.1, 0.4) * thumb_len, ix.joints[0].head<2>());
    web.edge = uCurve(a, web.apex, b, web.e_s);
    web.apex = web.edge[12];
    web.limb_a = limbOf(ix, 0, 1);
    web.limb_b = limbOf(th, 0, 2);
    web.reach = 45.0 * s;
    web.ramp = rng.uniform(18.0, 28.0) * s;
    web.h_edge = rng.uniform(6.0, 8.5) * w;
    web.h_base = 17.5 * w;
    web.edge_radius = 4.0 * w;
    web.blend_mm = 8.0;
  }
  const std::array<std::pair<int, Gap>, 3> web_pairs = {
      {{1, Gap::IndexMiddle}, {2, Gap::MiddleRing}, {3, Gap::RingLittle}}};
  for (const auto& [ia, g] : web_pairs) {
    const SynthFinger& fa = h.fingers[ia];
    const SynthFinger& fb = h.fingers[ia + 1];
    const Eigen::Vector2d da = (fa.joints[1] - fa.joints[0]).head<2>().normalized();
    const Eigen::Vector2d db = (fb.joints[1] - fb.joints[0]).head<2>().normalized();
    SynthWeb& web = h.webs[idx(g)];
    web.e_s = (da + db).normalized();
    const Eigen::Vector2d mid = 0.5 * (fa.joints[0].head<2>() + fb.joints[0].head<2>());
    // Depth of the web from the metacarpal-head level: the MCP lies a median ~0.9 FW proximal of
    // the level of its neighbouring gaps (0.3 - 1.5 FW), as in the person-made 11k labels.
    const double depth = rng.normalClipped(1.1, 0.3, 0.5, 1.75) * fw;
    const Eigen::Vector2d guess = mid + web.e_s * depth;
    // The apex midway between the two digits' surfaces at that level.
    const Eigen::Vector2d pa = fa.joints[0].head<2>(), pb = fb.joints[0].head<2>();
    const Eigen::Vector2d qa = pa + da * (guess - pa).dot(da), qb = pb + db * (guess - pb).dot(db);
    const double ra = 0.5 * (fa.radii[0] + fa.radii[1]), rb = 0.5 * (fb.radii[0] + fb.radii[1]);
    const Eigen::Vector2d u = (qb - qa).normalized();
    const double free_gap = (qb - qa).norm() - ra - rb;
    web.apex = qa + u * (ra + 0.5 * std::max(free_gap, 0.0));
    // The U of the free edge climbs about a third of a finger width up the fingers' sides.
    const double climb = rng.uniform(0.3, 0.45) * fw;
    const Eigen::Vector2d a =
        sidePoint(fa, 0, (web.apex - pa).dot(da) + climb, fb.joints[0].head<2>());
    const Eigen::Vector2d b =
        sidePoint(fb, 0, (web.apex - pb).dot(db) + climb, fa.joints[0].head<2>());
    web.edge = uCurve(a, web.apex, b, web.e_s);
    web.apex = web.edge[12];
    web.limb_a = limbOf(fa, 0, 1);
    web.limb_b = limbOf(fb, 0, 1);
    web.reach = 1.3 * fw + depth;
    web.ramp = 1.1 * fw;
    web.h_edge = rng.uniform(0.38, 0.5) * (fa.radii[1] + fb.radii[1]);
    web.h_base = 0.95 * (fa.radii[0] + fb.radii[0]);
    web.edge_radius = 2.5 * w;
    web.blend_mm = 3.0;
  }

  // --- Forearm.
  {
    SynthForearm& fa = h.forearm;
    const double deviation = rng.normal(0.0, 5.0) * kDeg;
    fa.dir = -dirOf(deviation);
    fa.origin = Eigen::Vector2d(0.0, 4.0 * s);
    fa.a0 = 28.5 * w * rng.uniform(0.95, 1.05);
    fa.a1 = fa.a0 * rng.uniform(1.18, 1.32);
    fa.b0 = 14.5 * w;
    fa.b1 = fa.b0 * rng.uniform(1.3, 1.5);
    fa.cap = 24.0 * s;
    fa.sleeve = rng.bernoulli(o.sleeve_probability);
    fa.sleeve_start = rng.uniform(35.0, 110.0) * s;
    fa.sleeve_thickness = rng.uniform(3.0, 8.0);
    fa.fold_amplitude = rng.uniform(0.6, 2.2);
    fa.fold_wavelength = rng.uniform(14.0, 30.0);
    fa.fold_phase = rng.uniform(0.0, 2.0 * std::numbers::pi);
    fa.cuff_wave = rng.uniform(0.5, 4.0);
    const double kind = rng.uniform();
    cv::Vec3f bgr;
    if (kind < 0.25) {  // dark: black, navy, charcoal
      bgr = {static_cast<float>(rng.uniform(20, 70)), static_cast<float>(rng.uniform(15, 45)),
             static_cast<float>(rng.uniform(15, 45))};
    } else if (kind < 0.45) {  // grey to white
      const float g = static_cast<float>(rng.uniform(110, 235));
      bgr = {g, g * 0.98f, g * 0.97f};
    } else {  // a colour
      const double hue = rng.uniform(0.0, 6.0), sat = rng.uniform(0.35, 0.85),
                   val = rng.uniform(90, 220);
      const int hi = static_cast<int>(hue) % 6;
      const double f = hue - std::floor(hue);
      const double p = val * (1 - sat), q = val * (1 - sat * f), t = val * (1 - sat * (1 - f));
      double r = 0, g = 0, b = 0;
      switch (hi) {
        case 0:
          r = val, g = t, b = p;
          break;
        case 1:
          r = q, g = val, b = p;
          break;
        case 2:
          r = p, g = val, b = t;
          break;
        case 3:
          r = p, g = q, b = val;
          break;
        case 4:
          r = t, g = p, b = val;
          break;
        default:
          r = val, g = p, b = q;
          break;
      }
      bgr = {static_cast<float>(b), static_cast<float>(g), static_cast<float>(r)};
    }
    fa.sleeve_bgr = bgr;
  }

  // --- Appearance.
  h.look.skin_tone = rng.uniform();
  h.look.skin_bgr = skinColour(h.look.skin_tone);
  for (int c = 0; c < 3; ++c)
    h.look.skin_bgr[c] =
        std::clamp(h.look.skin_bgr[c] + static_cast<float>(rng.normal(0, 4)), 20.0f, 250.0f);
  h.look.nail_polish = rng.bernoulli(o.nail_polish_probability);
  {
    static const std::array<cv::Vec3f, 7> polish = {
        cv::Vec3f{40, 30, 190}, cv::Vec3f{90, 40, 200},   cv::Vec3f{120, 60, 150},
        cv::Vec3f{30, 25, 30},  cv::Vec3f{150, 150, 225}, cv::Vec3f{60, 40, 120},
        cv::Vec3f{170, 90, 60}};
    h.look.polish_bgr = polish[static_cast<std::size_t>(rng.uniformInt(0, 6))];
  }
  h.look.crease_strength = rng.uniform(0.10, 0.22);
  h.look.texture_seed = rng.next64();

  // --- Mirror for a left hand.
  if (h.side == HandSide::Left) {
    for (SynthFinger& f : h.fingers) {
      for (auto& j : f.joints) mirror(j);
      mirror(f.tip);
      mirror(f.nail_side);
    }
    for (SynthCapsule& c : h.capsules) {
      mirror(c.a);
      mirror(c.b);
    }
    for (SynthBump& b : h.knuckles) {
      mirror(b.centre);
      mirror(b.dir);
    }
    for (auto& p : h.palm.polygon) mirror(p);
    std::reverse(h.palm.polygon.begin(), h.palm.polygon.end());
    h.palm.centre_x = -h.palm.centre_x;
    for (SynthWeb& web : h.webs) {
      mirror(web.apex);
      mirror(web.e_s);
      for (auto& p : web.edge) mirror(p);
      for (auto& p : web.limb_a.axis) mirror(p);
      for (auto& p : web.limb_b.axis) mirror(p);
    }
    mirror(h.forearm.origin);
    mirror(h.forearm.dir);
    for (double& sp : h.spread_deg) sp = -sp;
  }

  // --- Keypoints.
  h.keypoints[0] = {h.forearm.origin.x(), 0.0, 0.95 * h.forearm.b0};
  const SynthFinger& th = h.fingers[0];
  h.keypoints[1] = th.joints[0];
  h.keypoints[2] = th.joints[1];
  h.keypoints[3] = th.joints[2];
  h.keypoints[4] = th.tip;
  for (int i = 1; i < kFingerCount; ++i) {
    const SynthFinger& f = h.fingers[i];
    const int b = 5 + 4 * (i - 1);
    h.keypoints[b] = f.joints[0];
    h.keypoints[b + 1] = f.joints[1];
    h.keypoints[b + 2] = f.joints[2];
    h.keypoints[b + 3] = f.tip;
  }

  // --- Bounds and height.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  auto grow = [&](const Eigen::Vector2d& p, double r) {
    lo = lo.cwiseMin(p - Eigen::Vector2d(r, r));
    hi = hi.cwiseMax(p + Eigen::Vector2d(r, r));
  };
  for (const SynthCapsule& c : h.capsules) {
    grow(c.a.head<2>(), c.ra);
    grow(c.b.head<2>(), c.rb);
  }
  for (const auto& p : h.palm.polygon) grow(p, 0.0);
  h.bounds_min = lo;
  h.bounds_max = hi;
  double top = std::max(h.palm.height_wrist, h.palm.height_knuckles) + 3.0 * w;
  for (const SynthCapsule& c : h.capsules) top = std::max({top, c.a.z() + c.ra, c.b.z() + c.rb});
  top = std::max(
      top, 2.0 * h.forearm.b1 +
               (h.forearm.sleeve ? h.forearm.sleeve_thickness + h.forearm.fold_amplitude : 0.0));
  h.max_height_mm = top + 3.0;  // + smooth-union bulges
  return h;
}

}  // namespace fj::core
