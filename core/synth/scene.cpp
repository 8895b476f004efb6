#include "synth/scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

namespace fj::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Vector2d tableAt(const CameraRays& rays, int u, int v) {
  const cv::Vec2f t = rays.table_xy.at<cv::Vec2f>(v, u);
  return {t[0], t[1]};
}

// Points whose visibility decides whether the hand is inside the view: every keypoint but the
// wrist, the sides and ends of the finger tips and the palm outline.
std::vector<Eigen::Vector3d> outlinePoints(const HandModel& hand) {
  std::vector<Eigen::Vector3d> pts;
  for (int k = 1; k < kHandKeypointCount; ++k) pts.push_back(hand.keypoints[k]);
  for (const SynthFinger& f : hand.fingers) {
    const Eigen::Vector2d d = (f.joints[3] - f.joints[2]).head<2>().normalized();
    const Eigen::Vector3d n(-d.y(), d.x(), 0.0);
    for (int j = 1; j < 4; ++j) {
      pts.push_back(f.joints[j] + f.radii[j] * n);
      pts.push_back(f.joints[j] - f.radii[j] * n);
    }
  }
  for (const auto& p : hand.palm.polygon) pts.emplace_back(p.x(), p.y(), 0.0);
  return pts;
}

bool inside(const PinholeCamera& cam, const Eigen::Vector3d& p_table, double margin) {
  const auto px = cam.project(p_table);
  return px && px->x() >= margin && px->y() >= margin &&
         px->x() <= cam.image_size.width - 1 - margin &&
         px->y() <= cam.image_size.height - 1 - margin;
}

// Crossing-number point-in-polygon test.
bool inPolygon(const std::array<Eigen::Vector2d, 4>& poly, const Eigen::Vector2d& p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y() > p.y()) != (poly[j].y() > p.y())) {
      const double x = poly[j].x() + (p.y() - poly[j].y()) * (poly[i].x() - poly[j].x()) /
                                         (poly[i].y() - poly[j].y());
      if (p.x() < x) in = !in;
    }
  }
  return in;
}

float bilinear(const cv::Mat& m, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= m.cols || y0 + 1 >= m.rows) return 0.0f;
  const float tx = static_cast<float>(x - x0), ty = static_cast<float>(y - y0);
  const float a = m.at<float>(y0, x0), b = m.at<float>(y0, x0 + 1);
  const float c = m.at<float>(y0 + 1, x0), d = m.at<float>(y0 + 1, x0 + 1);
  return (a + (b - a) * tx) * (1 - ty) + (c + (d - c) * tx) * ty;
}

}  // namespace

double pixelFootprintMm(const PinholeCamera& camera) {
  const Eigen::Vector2d c(0.5 * (camera.image_size.width - 1),
                          0.5 * (camera.image_size.height - 1));
  const auto a = camera.intersectTable(c), b = camera.intersectTable(c + Eigen::Vector2d(1, 0));
  if (!a || !b) return 0.5;
  return (*a - *b).norm();
}

HandPose placeHand(Rng& rng, const HandModel& hand, const std::vector<const CameraRays*>& cameras,
                   bool partial, int edge) {
  const CameraRays& ref = *cameras.front();
  const int W = ref.camera.image_size.width, H = ref.camera.image_size.height;
  const std::vector<Eigen::Vector3d> outline = outlinePoints(hand);
  Eigen::Vector3d palm_centre = Eigen::Vector3d::Zero();
  for (const auto& p : hand.palm.polygon) palm_centre += Eigen::Vector3d(p.x(), p.y(), 0.0);
  palm_centre /= static_cast<double>(hand.palm.polygon.size());
  const Eigen::Vector2d centre = tableAt(ref, W / 2, H / 2);
  HandPose best;
  int best_out = 1 << 30;
  for (int attempt = 0; attempt < 400; ++attempt) {
    const int e = edge >= 0 ? edge : rng.uniformInt(0, 3);
    cv::Point a, b;  // the two corners of the edge, px
    switch (e) {
      case 0:
        a = {0, H - 1}, b = {W - 1, H - 1};
        break;
      case 1:
        a = {0, 0}, b = {W - 1, 0};
        break;
      case 2:
        a = {0, 0}, b = {0, H - 1};
        break;
      default:
        a = {W - 1, 0}, b = {W - 1, H - 1};
        break;
    }
    const Eigen::Vector2d ta = tableAt(ref, a.x, a.y), tb = tableAt(ref, b.x, b.y);
    const Eigen::Vector2d mid = 0.5 * (ta + tb);
    const Eigen::Vector2d tangent = (tb - ta).normalized();
    Eigen::Vector2d inward(-tangent.y(), tangent.x());
    if (inward.dot(centre - mid) < 0) inward = -inward;
    const double turn = rng.uniform(-35.0, 35.0) * kDeg;
    const Eigen::Vector2d axis(std::cos(turn) * inward.x() - std::sin(turn) * inward.y(),
                               std::sin(turn) * inward.x() + std::cos(turn) * inward.y());
    const double half = 0.5 * (tb - ta).norm();
    const double depth = partial ? rng.uniform(10.0, 170.0) : rng.uniform(12.0, 70.0);
    const double lateral = rng.uniform(-0.45, 0.45) * 2.0 * half * (partial ? 1.0 : 0.8);
    const Eigen::Vector2d wrist = mid + inward * depth + tangent * lateral;
    HandPose pose{wrist.x(), wrist.y(), std::atan2(-axis.x(), axis.y())};
    int out = 0;
    for (const CameraRays* cam : cameras)
      for (const auto& p : outline)
        if (!inside(cam->camera, pose.toTable(p), 6.0)) ++out;
    if (!partial) {
      if (out == 0) return pose;
    } else {
      bool palm_in = true;
      for (const CameraRays* cam : cameras)
        palm_in = palm_in && inside(cam->camera, pose.toTable(palm_centre), 20.0);
      int tips_out = 0;
      for (int f = 0; f < kFingerCount; ++f)
        if (!inside(ref.camera, pose.toTable(hand.fingers[f].tip), 0.0)) ++tips_out;
      if (palm_in && tips_out >= 1) return pose;
      out = palm_in ? 1000 - tips_out : 1 << 20;
    }
    if (out < best_out) {
      best_out = out;
      best = pose;
    }
  }
  return best;
}

void handExtent(const HandModel& hand, double forearm_mm, Eigen::Vector2d& lo,
                Eigen::Vector2d& hi) {
  lo = hand.bounds_min - Eigen::Vector2d(4, 4);
  hi = hand.bounds_max + Eigen::Vector2d(4, 4);
  const SynthForearm& fa = hand.forearm;
  const double w = fa.a1 + (fa.sleeve ? fa.sleeve_thickness : 0.0) + 3.0;
  const Eigen::Vector2d perp(-fa.dir.y(), fa.dir.x());
  for (double s : {-fa.cap, std::min(forearm_mm, fa.length)})
    for (double u : {-w, w}) {
      const Eigen::Vector2d q = fa.origin + s * fa.dir + u * perp;
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
}

HeightField visibleHeightField(const HandModel& hand, const HandPose& pose,
                               const std::vector<const CameraRays*>& cameras, double cell_mm) {
  Eigen::Vector2d vlo(1e9, 1e9), vhi(-1e9, -1e9);
  for (const CameraRays* cam : cameras) {
    Eigen::Vector2d lo, hi;
    viewFootprint(*cam, lo, hi);
    for (const Eigen::Vector2d& c :
         {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
      const Eigen::Vector3d l = pose.toLocal({c.x(), c.y(), 0.0});
      vlo = vlo.cwiseMin(l.head<2>());
      vhi = vhi.cwiseMax(l.head<2>());
    }
  }
  vlo -= Eigen::Vector2d(40, 40);
  vhi += Eigen::Vector2d(40, 40);
  Eigen::Vector2d lo, hi;
  handExtent(hand, 700.0, lo, hi);
  lo = lo.cwiseMax(vlo);
  hi = hi.cwiseMin(vhi);
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) {
    lo = hand.bounds_min;
    hi = lo + Eigen::Vector2d(4 * cell_mm, 4 * cell_mm);
  }
  return buildHeightField(hand, lo, hi, cell_mm);
}

SynthView measureView(const HandModel& hand, const HandPose& pose, const PinholeCamera& camera,
                      const HandLayer& layer) {
  SynthView view;
  auto project = [&](const Eigen::Vector3d& local, Eigen::Vector3d& table) {
    table = pose.toTable(local);
    const auto px = camera.project(table);
    return px ? *px : Eigen::Vector2d(-1e6, -1e6);
  };
  auto partAt = [&](const Eigen::Vector2d& px) -> std::uint8_t {
    const int u = static_cast<int>(std::lround(px.x())), v = static_cast<int>(std::lround(px.y()));
    if (u < 0 || v < 0 || u >= layer.part.cols || v >= layer.part.rows) return part::kNone;
    return layer.part.at<std::uint8_t>(v, u);
  };
  for (int k = 0; k < kHandKeypointCount; ++k) {
    SynthKeypoint& kp = view.keypoints[k];
    kp.px = project(hand.keypoints[k], kp.table_mm);
    if (!camera.contains(kp.px)) {
      kp.visibility = 0;
      continue;
    }
    const int f = keypointFinger(k);
    const std::uint8_t p = partAt(kp.px);
    const int pf = part::fingerOf(p);
    bool covered = p == part::kSleeve || (pf >= 0 && pf != f);
    if (f >= 0 && p == part::kForearm) covered = true;
    kp.visibility = covered ? 1 : 2;
  }

  // Finger width: the middle finger's PIP sides at axis height.
  {
    const SynthFinger& m = hand.fingers[idx(Finger::Middle)];
    const Eigen::Vector2d d = ((m.joints[1] - m.joints[0]).head<2>().normalized() +
                               (m.joints[2] - m.joints[1]).head<2>().normalized())
                                  .normalized();
    const Eigen::Vector3d n(-d.y(), d.x(), 0.0);
    Eigen::Vector3d t;
    const Eigen::Vector2d a = project(m.joints[1] + m.radii[1] * n, t);
    const Eigen::Vector2d b = project(m.joints[1] - m.radii[1] * n, t);
    view.finger_width_px = (a - b).norm();
  }

  // Gaps: the deepest visible table point between the two digits, from the rendered coverage.
  const double fw = view.finger_width_px;
  for (int g = 0; g < kGapCount; ++g) {
    const SynthFinger& fa = hand.fingers[g == 0 ? 0 : g];
    const SynthFinger& fb = hand.fingers[g == 0 ? 1 : g + 1];
    const int ja = g == 0 ? 1 : 0;  // thumb: MCP -> IP; fingers: MCP -> PIP
    Eigen::Vector3d t;
    const Eigen::Vector2d a0 = project(fa.joints[ja], t), a1 = project(fa.joints[ja + 1], t);
    const Eigen::Vector2d b0 = project(fb.joints[0], t), b1 = project(fb.joints[1], t);
    const Eigen::Vector2d e = ((a1 - a0).normalized() + (b1 - b0).normalized()).normalized();
    const Eigen::Vector2d mid = 0.5 * (a0 + b0);
    SynthGap& gap = view.gaps[g];
    Eigen::Vector3d apex_table;
    const Eigen::Vector2d apex_px =
        project(Eigen::Vector3d(hand.webs[g].apex.x(), hand.webs[g].apex.y(), 0.0), apex_table);
    const double s_apex = (apex_px - mid).dot(e);
    // Search the quadrilateral between the two digits (extended a little towards the palm).
    const std::array<Eigen::Vector2d, 4> quad = {a0 - e * 0.5 * fw, a1, b1, b0 - e * 0.5 * fw};
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    for (const auto& q : quad) {
      u0 = std::min(u0, q.x());
      v0 = std::min(v0, q.y());
      u1 = std::max(u1, q.x());
      v1 = std::max(v1, q.y());
    }
    const int iu0 = std::max(0, static_cast<int>(std::floor(u0)));
    const int iv0 = std::max(0, static_cast<int>(std::floor(v0)));
    const int iu1 = std::min(layer.alpha.cols - 1, static_cast<int>(std::ceil(u1)));
    const int iv1 = std::min(layer.alpha.rows - 1, static_cast<int>(std::ceil(v1)));
    double best_s = 1e18;
    Eigen::Vector2d best(0, 0);
    for (int v = iv0; v <= iv1; ++v) {
      const float* A = layer.alpha.ptr<float>(v);
      for (int u = iu0; u <= iu1; ++u) {
        if (A[u] >= 0.5f) continue;
        const Eigen::Vector2d p(u, v);
        const double s = (p - mid).dot(e);
        if (s >= best_s || !inPolygon(quad, p)) continue;
        best_s = s;
        best = p;
      }
    }
    const bool visible_table = best_s < s_apex + 0.6 * fw;
    if (visible_table) {
      // Sub-pixel: walk back towards the palm to where the coverage reaches one half.
      Eigen::Vector2d p = best;
      for (double step = 0.0; step <= 3.0; step += 0.05) {
        const Eigen::Vector2d q = best - e * step;
        if (bilinear(layer.alpha, q.x(), q.y()) >= 0.5f) break;
        p = q;
      }
      gap.px = p;
      const auto on_table = camera.intersectTable(p);
      gap.table_mm = on_table ? *on_table : apex_table;
      gap.visibility = camera.contains(p) ? 2 : 0;
    } else {
      gap.px = apex_px;
      gap.table_mm = apex_table;
      gap.visibility = camera.contains(apex_px) ? 1 : 0;
    }
  }

  // Fully inside: every keypoint but the wrist inside and no hand pixel on the image border.
  bool in = true;
  for (int k = 1; k < kHandKeypointCount; ++k) in = in && view.keypoints[k].visibility > 0;
  const cv::Mat& P = layer.part;
  for (int u = 0; u < P.cols && in; ++u)
    in =
        !part::isHand(P.at<std::uint8_t>(0, u)) && !part::isHand(P.at<std::uint8_t>(P.rows - 1, u));
  for (int v = 0; v < P.rows && in; ++v)
    in =
        !part::isHand(P.at<std::uint8_t>(v, 0)) && !part::isHand(P.at<std::uint8_t>(v, P.cols - 1));
  view.fully_inside = in;
  return view;
}

cv::Mat motionKernel(double length_px, double angle_rad) {
  const int half = std::max(1, static_cast<int>(std::ceil(0.5 * length_px)));
  const int size = 2 * half + 1;
  const int up = 8;
  cv::Mat big = cv::Mat::zeros(size * up, size * up, CV_32F);
  const cv::Point2d c(0.5 * size * up, 0.5 * size * up);
  const cv::Point2d d(std::cos(angle_rad) * 0.5 * length_px * up,
                      std::sin(angle_rad) * 0.5 * length_px * up);
  cv::line(big, c - d, c + d, cv::Scalar(1.0), up, cv::LINE_AA);
  cv::Mat k;
  cv::resize(big, k, cv::Size(size, size), 0, 0, cv::INTER_AREA);
  const double s = cv::sum(k)[0];
  if (s > 0) k /= s;
  return k;
}

cv::Mat composite(const cv::Mat& table_albedo, const cv::Mat& light, const HandLayer& layer,
                  const cv::Mat& kernel) {
  cv::Mat colour = layer.colour, alpha = layer.alpha, shadow = layer.shadow;
  if (!kernel.empty() && !layer.roi.empty()) {
    const int r = kernel.cols / 2 + 1;
    const cv::Rect full(0, 0, colour.cols, colour.rows);
    const cv::Rect box = cv::Rect(layer.roi.x - r, layer.roi.y - r, layer.roi.width + 2 * r,
                                  layer.roi.height + 2 * r) &
                         full;
    colour = layer.colour.clone();
    alpha = layer.alpha.clone();
    shadow = layer.shadow.clone();
    cv::filter2D(layer.colour(box), colour(box), -1, kernel, cv::Point(-1, -1), 0,
                 cv::BORDER_REPLICATE);
    cv::filter2D(layer.alpha(box), alpha(box), -1, kernel, cv::Point(-1, -1), 0,
                 cv::BORDER_REPLICATE);
    cv::filter2D(layer.shadow(box), shadow(box), -1, kernel, cv::Point(-1, -1), 0,
                 cv::BORDER_REPLICATE);
  }
  cv::Mat out(table_albedo.size(), CV_32FC3);
  for (int v = 0; v < out.rows; ++v) {
    const cv::Vec3f* T = table_albedo.ptr<cv::Vec3f>(v);
    const cv::Vec3f* C = colour.ptr<cv::Vec3f>(v);
    const float* A = alpha.ptr<float>(v);
    const float* S = shadow.ptr<float>(v);
    const float* L = light.ptr<float>(v);
    cv::Vec3f* O = out.ptr<cv::Vec3f>(v);
    for (int u = 0; u < out.cols; ++u) O[u] = (T[u] * (S[u] * (1.0f - A[u])) + C[u]) * L[u];
  }
  return out;
}

cv::Mat finishImage(const cv::Mat& clean, double sigma, std::uint64_t noise_seed) {
  cv::Mat blurred;
  cv::GaussianBlur(clean, blurred, cv::Size(5, 5), 0.6, 0.6, cv::BORDER_REPLICATE);
  if (sigma > 0.0) {
    cv::Mat noise(clean.size(), CV_32FC3);
    cv::RNG rng(noise_seed | 1u);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
    blurred += noise;
  }
  cv::Mat out;
  blurred.convertTo(out, CV_8UC3);
  return out;
}

}  // namespace fj::core
