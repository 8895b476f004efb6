#include "drawn_hand.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

namespace fj::test {
namespace {

struct FingerShape {
  cv::Point2d mcp;   // canonical 400x300 frame, fingers pointing down (+y)
  double angle_deg;  // direction, from +y turned towards +x
  double length;     // MCP to tip, px
  double width;
};

}  // namespace

DrawnHand drawHand(const HandPose& pose) {
  const double s = pose.size.width / 400.0;
  const cv::Point2d centre(pose.size.width / 2.0, pose.size.height / 2.0);
  const double a = pose.angle_deg * CV_PI / 180.0;
  // Canonical px -> frame px.
  auto T = [&](cv::Point2d p) {
    if (pose.mirror) p.x = 400.0 - p.x;
    p += pose.shift;
    const cv::Point2d q = (p - cv::Point2d(200, 150)) * s;
    return centre + cv::Point2d(q.x * std::cos(a) - q.y * std::sin(a),
                                q.x * std::sin(a) + q.y * std::cos(a));
  };
  auto I = [](cv::Point2d p) {
    return cv::Point(static_cast<int>(std::lround(p.x * 16)),
                     static_cast<int>(std::lround(p.y * 16)));
  };

  // The table: a dark cloth with a soft falloff of light.
  cv::Mat table(pose.size, CV_8UC3);
  for (int y = 0; y < table.rows; ++y)
    for (int x = 0; x < table.cols; ++x) {
      const double r = std::hypot(x - centre.x, y - centre.y) / std::hypot(centre.x, centre.y);
      const double v = 62.0 - 18.0 * r * r;
      table.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(v), cv::saturate_cast<uchar>(v + 3),
                    cv::saturate_cast<uchar>(v + 6));
    }

  const std::array<FingerShape, 5> fingers = {{
      {{262, 118}, 50, 78, 25},   // thumb
      {{236, 160}, 7, 86, 22},    // index
      {{209, 166}, 0, 96, 23},    // middle
      {{182, 162}, -7, 88, 22},   // ring
      {{157, 150}, -15, 68, 20},  // little
  }};
  cv::Mat image = table.clone();
  const cv::Scalar skin(120, 150, 205);
  // Forearm from beyond the top edge to the palm, then the palm.
  std::vector<cv::Point> arm;
  for (const cv::Point2d p : {cv::Point2d(160, -200), cv::Point2d(250, -200), cv::Point2d(255, 110),
                              cv::Point2d(155, 110)})
    arm.push_back(I(T(p)));
  cv::fillConvexPoly(image, arm, skin, cv::LINE_AA, 4);
  const cv::Point2d palm = T({205, 120});
  cv::ellipse(image, I(palm),
              cv::Size(static_cast<int>(62 * s * 16), static_cast<int>(52 * s * 16)),
              pose.angle_deg, 0, 360, skin, cv::FILLED, cv::LINE_AA, 4);

  DrawnHand out;
  core::ImageLabels& lab = out.labels;
  lab.width = pose.size.width;
  lab.height = pose.size.height;
  lab.hand = pose.mirror ? "left" : "right";
  lab.table = "dark";
  lab.finger_width_px = 23.0 * s;
  for (int f = 0; f < core::kFingerCount; ++f) {
    const FingerShape& fs = fingers[f];
    const double fa = fs.angle_deg * CV_PI / 180.0;
    const cv::Point2d dir(std::sin(fa), std::cos(fa));
    const cv::Point2d end = fs.mcp + dir * fs.length;
    const int thick = static_cast<int>(std::lround(fs.width * s));
    cv::line(image, I(T(fs.mcp)), I(T(end)), skin, thick, cv::LINE_AA, 4);
    const auto finger = static_cast<core::Finger>(f);
    auto put = [&](core::JointKind k, double along) {
      const int i = core::keypointIndex(finger, k);
      if (i < 0) return;
      lab.keypoints[i].pos = T(fs.mcp + dir * along);
      lab.keypoints[i].visibility = 2;
    };
    put(core::JointKind::Mcp, 0.0);
    put(core::JointKind::Tip, fs.length + fs.width / 2.0);
    if (f == 0) {
      put(core::JointKind::Pip, 0.55 * fs.length);
    } else {
      put(core::JointKind::Pip, 0.48 * fs.length);
      put(core::JointKind::Dip, 0.76 * fs.length);
    }
  }
  // Gaps: between neighbouring fingers where their edges meet the palm.
  // Gaps: the palm's edge (the web) midway between neighbouring MCPs.
  for (int g = 0; g < core::kGapCount; ++g) {
    const double x = 0.5 * (fingers[g].mcp.x + fingers[g + 1].mcp.x);
    const double u = std::clamp((x - 205.0) / 62.0, -1.0, 1.0);
    lab.gaps[g] = {T({x, 120.0 + 52.0 * std::sqrt(1.0 - u * u)}), 2};
  }

  // Independent sensor noise on frame and background.
  std::mt19937 rng(pose.seed);
  auto noisy = [&](const cv::Mat& m) {
    cv::Mat n(m.size(), CV_16SC3);
    cv::randn(n, 0, pose.noise_sigma);  // cv's own RNG, reseeded below for determinism
    cv::Mat out16;
    m.convertTo(out16, CV_16SC3);
    out16 += n;
    cv::Mat out8;
    out16.convertTo(out8, CV_8UC3);
    return out8;
  };
  cv::theRNG().state = rng();
  out.image = noisy(image);
  out.background = noisy(table);
  return out;
}

}  // namespace fj::test
