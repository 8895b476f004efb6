#include "stereo/centre_line.h"

#include <Eigen/Dense>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "detector/image_io.h"

namespace fj::core {
namespace {

float sample(const cv::Mat& m, double x, double y) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= m.cols || y0 + 1 >= m.rows) return std::nanf("");
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = m.ptr<float>(y0) + x0;
  const float* r1 = m.ptr<float>(y0 + 1) + x0;
  return (1.f - fy) * ((1.f - fx) * r0[0] + fx * r0[1]) + fy * ((1.f - fx) * r1[0] + fx * r1[1]);
}

// Offsets of the cross-sections from the joint along the finger, towards the tip, in finger widths.
std::vector<double> sectionOffsets(Finger finger, JointKind kind) {
  const bool thumb = finger == Finger::Thumb;
  switch (kind) {
    case JointKind::Tip:
      return thumb ? std::vector<double>{-1.6, -1.4, -1.2, -1.0}
                   : std::vector<double>{-2.0, -1.75, -1.5, -1.25};
    case JointKind::Dip:
      return {-0.9, -0.65, -0.4, -0.15};
    case JointKind::Pip:
      return thumb ? std::vector<double>{-0.6, -0.4, -0.2, 0.0, 0.2}
                   : std::vector<double>{-0.6, -0.3, 0.0, 0.3, 0.6};
    case JointKind::Mcp:
      return thumb ? std::vector<double>{0.5, 0.7, 0.9, 1.1}
                   : std::vector<double>{1.3, 1.55, 1.8, 2.05};
  }
  return {};
}

struct Edge {
  double u = 0.0;     // position along the section, px
  double grad = 0.0;  // signed grey-level gradient there, per px
};

// The strongest edge of `profile` (sampled at `step` px from u0) within [lo, hi] px whose
// gradient has the sign `polarity` (+1 rising, -1 falling along the profile).
std::optional<Edge> strongestEdge(const std::vector<float>& profile, double u0, double step,
                                  double lo, double hi, int polarity) {
  const int n = static_cast<int>(profile.size());
  const int half = std::max(1, static_cast<int>(std::lround(0.5 / step)));  // +-0.5 px
  auto grad = [&](int i) -> double {
    if (i - half < 0 || i + half >= n) return 0.0;
    const float a = profile[static_cast<std::size_t>(i - half)];
    const float b = profile[static_cast<std::size_t>(i + half)];
    if (std::isnan(a) || std::isnan(b)) return 0.0;
    return (b - a) / (2.0 * half * step);
  };
  int best = -1;
  double best_abs = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u = u0 + i * step;
    if (u < lo || u > hi) continue;
    const double g = polarity * grad(i);
    if (g > best_abs) {
      best_abs = g;
      best = i;
    }
  }
  if (best <= 0 || best >= n - 1) return std::nullopt;
  const double gm = polarity * grad(best - 1), g0 = best_abs, gp = polarity * grad(best + 1);
  const double den = gm - 2.0 * g0 + gp;
  double shift = den < 0.0 ? 0.5 * (gm - gp) / den : 0.0;
  shift = std::clamp(shift, -0.5, 0.5);
  return Edge{u0 + (best + shift) * step, grad(best)};
}

}  // namespace

CentreLineMeasurer::CentreLineMeasurer(const cv::Mat& image, const DetectionResult& detection)
    : detection_(detection) {
  if (image.empty() || image.depth() != CV_8U) return;
  toGrey8(image).convertTo(grey_, CV_32F);
  cv::GaussianBlur(grey_, grey_, cv::Size(0, 0), 1.0);
}

std::optional<CentreLine> CentreLineMeasurer::measure(Finger finger, JointKind kind,
                                                      double edge_sigma_px) const {
  if (grey_.empty() || !detection_.hasJoints()) return std::nullopt;
  const FingerResult& fr = detection_.fingers[idx(finger)];
  const Keypoint& joint = fr.joint(kind);
  if (!joint.valid) return std::nullopt;
  Eigen::Vector2d d(fr.direction.x, fr.direction.y);
  if (d.norm() < 0.5 && fr.tip.valid && fr.mcp.valid)
    d = Eigen::Vector2d(fr.tip.pos.x - fr.mcp.pos.x, fr.tip.pos.y - fr.mcp.pos.y);
  if (d.norm() < 1e-6) return std::nullopt;
  d.normalize();
  const Eigen::Vector2d n(-d.y(), d.x());
  const double w = fr.width_px > 0.f ? fr.width_px : detection_.finger_width_px;
  if (!(w >= 4.0)) return std::nullopt;
  const Eigen::Vector2d p0(joint.pos.x, joint.pos.y);
  // A long finger's knuckle lies inside the palm, where the finger has no free edges, and the
  // detector places it less surely along the finger than the PIP (its 2D error is two to three
  // times the PIP's): sections anchored at the MCP's own place lie just beyond the webs, where the
  // slits between the fingers are narrow, and move with its error. So the sections are the PIP's,
  // and the line through them is extended to the MCP. On the README's generated stereo pairs this
  // took the usable MCPs from a third of the triangulated ones to three fifths, and the SD of the
  // long fingers' MCP heights from 5.7-5.9 to 3.5-3.7 mm.
  const bool via_pip = kind == JointKind::Mcp && finger != Finger::Thumb && fr.pip.valid;
  const Eigen::Vector2d anchor = via_pip ? Eigen::Vector2d(fr.pip.pos.x, fr.pip.pos.y) : p0;
  // The anchor in the joint's frame: along the finger and across it, px.
  const double anchor_along = (anchor - p0).dot(d), anchor_across = (anchor - p0).dot(n);

  const double step = 0.25;
  const double reach = 0.9 * w;
  const int samples = static_cast<int>(2.0 * reach / step) + 1;
  std::vector<double> along, across, widths;
  std::vector<float> profile(static_cast<std::size_t>(samples));
  for (double s : sectionOffsets(finger, via_pip ? JointKind::Pip : kind)) {
    const Eigen::Vector2d c = anchor + s * w * d;
    for (int i = 0; i < samples; ++i) {
      const Eigen::Vector2d q = c + (-reach + i * step) * n;
      profile[static_cast<std::size_t>(i)] = sample(grey_, q.x(), q.y());
    }
    // Entering the finger and leaving it: opposite polarities, the sign depending on whether the
    // skin is brighter than the table. Of the two readings, the one with the stronger pair of
    // edges (a neighbouring finger's near edge has the wrong polarity for this finger's far edge).
    std::optional<Edge> a, b;
    double strength = 0.0;
    for (int skin : {+1, -1}) {
      const auto ea = strongestEdge(profile, -reach, step, -0.8 * w, -0.2 * w, skin);
      const auto eb = strongestEdge(profile, -reach, step, 0.2 * w, 0.8 * w, -skin);
      if (!ea || !eb) continue;
      const double st = std::min(std::abs(ea->grad), std::abs(eb->grad));
      if (st > strength) {
        strength = st;
        a = ea;
        b = eb;
      }
    }
    // A clear contrast and a plausible width.
    if (!a || !b || strength < 3.0) continue;
    const double width = b->u - a->u;
    if (width < 0.6 * w || width > 1.5 * w) continue;
    along.push_back(anchor_along + s * w);
    across.push_back(anchor_across + 0.5 * (a->u + b->u));
    widths.push_back(width);
  }
  if (along.size() < 3) return std::nullopt;
  // Least squares across = alpha + beta * along.
  Eigen::MatrixXd A(static_cast<Eigen::Index>(along.size()), 2);
  Eigen::VectorXd y(static_cast<Eigen::Index>(along.size()));
  for (std::size_t i = 0; i < along.size(); ++i) {
    A(static_cast<Eigen::Index>(i), 0) = 1.0;
    A(static_cast<Eigen::Index>(i), 1) = along[i];
    y(static_cast<Eigen::Index>(i)) = across[i];
  }
  const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(y);
  const Eigen::VectorXd res = A * ab - y;
  CentreLine line;
  line.residual_px = std::sqrt(res.squaredNorm() / static_cast<double>(along.size()));
  if (line.residual_px > 0.08 * w || std::abs(ab(1)) > 0.35) return std::nullopt;
  line.point = p0 + ab(0) * n;
  line.direction = (d + ab(1) * n).normalized();
  double sum = 0.0;
  for (double v : widths) sum += v;
  line.width_px = sum / static_cast<double>(widths.size());
  line.sections = static_cast<int>(along.size());
  // The lever is taken at the anchor: for an MCP measured at its PIP, the extension's own lever
  // (about 2.6) would let the rows' correction (stereo_detector.cpp) move the MCP across the line
  // instead of along the finger, where its place is uncertain; on the same pairs that spread the
  // usable MCPs' heights more (SD 4.6 / 4.4 mm against 4.2 / 3.9, dark / light table) and raised
  // the 99th percentile of all joints' 3D errors (12.5 / 11.7 mm against 10.7 / 10.2).
  double mean = 0.0, sxx = 0.0;
  for (double a : along) mean += (a - anchor_along) / static_cast<double>(along.size());
  for (double a : along) sxx += (a - anchor_along - mean) * (a - anchor_along - mean);
  const double lever =
      std::sqrt(1.0 / static_cast<double>(along.size()) + mean * mean / std::max(sxx, 1e-9));
  line.sigma_px = std::max(line.residual_px, edge_sigma_px) * lever;
  return line;
}

}  // namespace fj::core
