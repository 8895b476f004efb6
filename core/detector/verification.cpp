#include "detector/verification.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "detector/geometry_util.h"

namespace fj::core {
namespace {

bool segmentsIntersect(cv::Point2f a, cv::Point2f b, cv::Point2f c, cv::Point2f d) {
  const float d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const float d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool within(double v, const std::array<double, 2>& range) {
  return v >= range[0] && v <= range[1];
}

}  // namespace

std::vector<Reason> verifyHand(const JointsResult& joints, const HandFrame& frame,
                               const SegmentationResult& seg, const VerificationOptions& options) {
  std::vector<Reason> reasons;
  auto add = [&](Reason r) {
    if (std::find(reasons.begin(), reasons.end(), r) == reasons.end()) reasons.push_back(r);
  };
  const auto& fingers = joints.fingers;
  const double fw = joints.finger_width;
  const double R = frame.palm_radius;

  // Every joint inside the hand area (the contour's signed distance: positive inside).
  const double tolerance = options.joint_outside_tolerance_fw * fw;
  for (const auto& f : fingers)
    for (const Keypoint* k : {&f.tip, &f.dip, &f.pip, &f.mcp})
      if (k->valid && cv::pointPolygonTest(seg.contour, k->pos, true) < -tolerance)
        add(Reason::JointOutsideHand);

  // Distances to the palm centre.
  for (const auto& f : fingers) {
    const double dt = cv::norm(f.tip.pos - frame.palm_centre) / R;
    const double dm = cv::norm(f.mcp.pos - frame.palm_centre) / R;
    if (!within(dt, options.tip_distance_r) || !within(dm, options.mcp_distance_r))
      add(Reason::JointDistanceImplausible);
  }

  // Fingers must not cross (tip..MCP segments of neighbours, thumb included) and MCPs not overlap.
  for (int f = 0; f + 1 < kFingerCount; ++f) {
    const auto& a = fingers[f];
    const auto& b = fingers[f + 1];
    if (segmentsIntersect(a.tip.pos, a.mcp.pos, b.tip.pos, b.mcp.pos)) add(Reason::FingersCross);
    if (f >= 1 && cv::norm(a.mcp.pos - b.mcp.pos) < options.min_mcp_separation_fw * fw)
      add(Reason::McpsOverlap);
  }
  auto angleDeg = [&](int a, int b) {
    const double c = std::clamp(dot(fingers[a].direction, fingers[b].direction), -1.f, 1.f);
    return std::acos(c) * 180.0 / CV_PI;
  };
  for (int f = 1; f + 1 < kFingerCount; ++f)
    if (angleDeg(f, f + 1) > options.max_finger_spread_deg) add(Reason::FingerSpreadImplausible);
  if (angleDeg(0, 1) > options.max_thumb_spread_deg) add(Reason::FingerSpreadImplausible);

  // Finger length proportions (tip to MCP) against the middle finger, the little finger against
  // the index, and the middle finger against the finger width.
  auto length = [&](int f) { return cv::norm(fingers[f].tip.pos - fingers[f].mcp.pos); };
  const double middle = length(2);
  if (middle <= 0 || !within(length(1) / middle, options.index_to_middle) ||
      !within(length(3) / middle, options.ring_to_middle) ||
      !within(length(4) / middle, options.little_to_middle) ||
      !(length(4) <= options.little_to_index_max * length(1)) ||
      !within(middle / std::max(fw, 1e-6), options.middle_length_fw))
    add(Reason::FingerLengthImplausible);

  // Widths of the long fingers against their median.
  std::vector<float> w;
  for (int f = 1; f < kFingerCount; ++f)
    if (fingers[f].width_px > 0) w.push_back(fingers[f].width_px);
  if (w.size() >= 2) {
    std::sort(w.begin(), w.end());
    const double med = w[w.size() / 2];
    for (float v : w)
      if (!within(v / med, options.finger_width_ratio)) add(Reason::FingerWidthImplausible);
  }
  return reasons;
}

}  // namespace fj::core
