#include "detector/overlay.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <string>

#include "detector/image_io.h"

namespace fj::core {

cv::Scalar fingerColour(Finger f) {
  // Okabe-Ito: orange, sky blue, bluish green, yellow, vermillion (as BGR).
  switch (f) {
    case Finger::Thumb:
      return {0, 159, 230};
    case Finger::Index:
      return {233, 180, 86};
    case Finger::Middle:
      return {115, 158, 0};
    case Finger::Ring:
      return {66, 228, 240};
    case Finger::Little:
      return {0, 94, 213};
  }
  return {255, 255, 255};
}

cv::Mat drawOverlay(const cv::Mat& frame, const DetectionResult& r, const OverlayLayers& layers) {
  cv::Mat out = toBgr8(frame, "overlay frame").clone();
  const double unit = std::max(1.0, std::min(out.cols, out.rows) / 300.0);
  const int thin = std::max(1, static_cast<int>(std::lround(unit)));
  const int radius = std::max(2, static_cast<int>(std::lround(2.5 * unit)));
  const double font = 0.35 * unit;
  const int shift = 4;  // sub-pixel drawing
  auto P = [&](cv::Point2f p) {
    return cv::Point(static_cast<int>(std::lround(p.x * 16)),
                     static_cast<int>(std::lround(p.y * 16)));
  };
  auto dot = [&](cv::Point2f p, const cv::Scalar& c, int rad) {
    cv::circle(out, P(p), rad * 16, cv::Scalar(0, 0, 0), thin + 2, cv::LINE_AA, shift);
    cv::circle(out, P(p), rad * 16, c, cv::FILLED, cv::LINE_AA, shift);
  };
  auto text = [&](const std::string& s, cv::Point2f p, const cv::Scalar& c) {
    const cv::Point at(static_cast<int>(p.x), static_cast<int>(p.y));
    cv::putText(out, s, at, cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(0, 0, 0), thin + 2,
                cv::LINE_AA);
    cv::putText(out, s, at, cv::FONT_HERSHEY_SIMPLEX, font, c, thin, cv::LINE_AA);
  };

  if (layers.hand_area && r.contour.size() > 2) {
    cv::Mat tint = out.clone();
    const std::vector<std::vector<cv::Point>> polys = {r.contour};
    cv::fillPoly(tint, polys, cv::Scalar(255, 120, 60));
    cv::addWeighted(tint, 0.25, out, 0.75, 0, out);
    cv::polylines(out, polys, true, cv::Scalar(255, 160, 90), thin, cv::LINE_AA);
    if (r.wrist_cut)
      cv::line(out, P(r.wrist_a), P(r.wrist_b), cv::Scalar(255, 255, 255), thin, cv::LINE_AA,
               shift);
  }
  if (layers.centre_axes && r.sd_main_px > 0) {
    const cv::Point2f a = r.axis_main * (2.0f * r.sd_main_px),
                      b = r.axis_minor * (2.0f * r.sd_minor_px);
    cv::arrowedLine(out, P(r.centre), P(r.centre + a), cv::Scalar(255, 255, 255), thin, cv::LINE_AA,
                    shift, 0.05);
    cv::line(out, P(r.centre - b), P(r.centre + b), cv::Scalar(200, 200, 200), thin, cv::LINE_AA,
             shift);
    dot(r.centre, cv::Scalar(255, 255, 255), radius);
  }
  const bool have_fingers = r.hasJoints();
  if (have_fingers && layers.finger_vectors) {
    for (Finger f : kAllFingers) {
      const FingerResult& fr = r.fingers[idx(f)];
      if (f == Finger::Thumb && fr.centre_line.size() > 1) {
        std::vector<cv::Point> line;
        for (const auto& p : fr.centre_line) line.push_back(P(p));
        cv::polylines(out, std::vector<std::vector<cv::Point>>{line}, false, fingerColour(f), thin,
                      cv::LINE_AA, shift);
      } else {
        cv::line(out, P(fr.tip.pos), P(fr.mcp.pos), fingerColour(f), thin, cv::LINE_AA, shift);
      }
    }
    for (const auto& split : r.gap_splits)
      for (std::size_t i = 1; i < split.size(); ++i)
        cv::line(out, P(split[i - 1]), P(split[i]), cv::Scalar(255, 0, 255), thin, cv::LINE_AA,
                 shift);
  }
  if (layers.gaps)
    for (const auto& g : r.gaps)
      if (g.valid) dot(g.pos, cv::Scalar(255, 0, 255), radius);
  if (layers.tips) {
    if (!have_fingers)
      for (const auto& c : r.tip_candidates) dot(c, cv::Scalar(0, 255, 255), radius);
    else
      for (Finger f : kAllFingers) dot(r.fingers[idx(f)].tip.pos, fingerColour(f), radius + thin);
  }
  if (have_fingers && layers.joints) {
    for (Finger f : kAllFingers) {
      const FingerResult& fr = r.fingers[idx(f)];
      for (const Keypoint* k : {&fr.dip, &fr.pip, &fr.mcp})
        if (k->valid) dot(k->pos, fingerColour(f), radius);
      if (layers.labels) {
        const cv::Point2f off(static_cast<float>(radius + 2 * thin), static_cast<float>(-radius));
        text(f == Finger::Thumb ? "IP" : "PIP", fr.pip.pos + off, fingerColour(f));
        text("MCP", fr.mcp.pos + off, fingerColour(f));
      }
    }
  }
  if (layers.reasons) {
    std::string line = std::string(toString(r.status));
    if (r.hand != Handedness::Unknown) line += "  " + std::string(toString(r.hand)) + " hand";
    for (const Reason reason : r.reasons) line += "  " + std::string(toString(reason));
    const cv::Scalar c =
        r.status == Status::Detected ? cv::Scalar(120, 230, 120) : cv::Scalar(80, 160, 255);
    text(line, cv::Point2f(6.f * static_cast<float>(unit), 14.f * static_cast<float>(unit)), c);
  }
  return out;
}

}  // namespace fj::core
