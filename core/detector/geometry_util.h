// Small 2D helpers shared by the detector stages (image px, x right, y down).
#pragma once

#include <cmath>
#include <opencv2/core.hpp>

namespace fj::core {

inline float dot(cv::Point2f a, cv::Point2f b) {
  return a.x * b.x + a.y * b.y;
}
inline float cross(cv::Point2f a, cv::Point2f b) {
  return a.x * b.y - a.y * b.x;
}
// `a` turned by +90 degrees in image coordinates.
inline cv::Point2f perp(cv::Point2f a) {
  return {-a.y, a.x};
}
inline cv::Point2f normalized(cv::Point2f a) {
  const float n = std::sqrt(a.x * a.x + a.y * a.y);
  return n > 0.f ? a * (1.f / n) : cv::Point2f(0.f, 0.f);
}

// Whether `p` lies where a bilinear sample of `img` reads the image: floor(v) in [0, size - 2] for
// both coordinates, that is 0 <= v < size - 1 (false for a non-finite `p`).
inline bool bilinearInside(const cv::Mat& img, cv::Point2f p) {
  return p.x >= 0.f && p.y >= 0.f && p.x < static_cast<float>(img.cols - 1) &&
         p.y < static_cast<float>(img.rows - 1);
}

// Bilinear sample of a CV_32F image at a point where bilinearInside holds (there floor is the
// truncation, cheaper than std::floor, which SSE2 has no instruction for).
inline float sampleBilinearInside(const cv::Mat& img, cv::Point2f p) {
  const int x0 = static_cast<int>(p.x), y0 = static_cast<int>(p.y);
  const float fx = p.x - static_cast<float>(x0), fy = p.y - static_cast<float>(y0);
  const float* r0 = img.ptr<float>(y0);
  const float* r1 = img.ptr<float>(y0 + 1);
  return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) +
         fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]);
}

// Bilinear sample of a CV_32F image; 0 outside it (where the 2 x 2 neighbourhood leaves it) and
// for a non-finite `p`.
inline float sampleBilinear(const cv::Mat& img, cv::Point2f p) {
  return bilinearInside(img, p) ? sampleBilinearInside(img, p) : 0.f;
}

// True when the nearest pixel of `p` is set in the CV_8U mask (halves round away from zero, as
// std::lround does; false for a non-finite `p`). Inlined: it is called per band sample.
inline bool inMask(const cv::Mat& mask, cv::Point2f p) {
  // The nearest pixel lies on the image exactly when -0.5 < coordinate < size - 0.5.
  if (!(p.x > -0.5f && p.y > -0.5f && p.x < static_cast<float>(mask.cols) - 0.5f &&
        p.y < static_cast<float>(mask.rows) - 0.5f))
    return false;
  // Both coordinates are now above -0.5: truncation and the exact fraction v - trunc(v) round
  // them.
  auto nearest = [](float v) {
    const int i = static_cast<int>(v);
    return v - static_cast<float>(i) >= 0.5f ? i + 1 : i;
  };
  return mask.at<unsigned char>(nearest(p.y), nearest(p.x)) != 0;
}

}  // namespace fj::core
