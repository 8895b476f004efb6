// Helpers shared by the synthetic generator tests.
#pragma once

#include <malloc.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>

#include "synth/generator.h"

namespace fj::core::test {

// Keeps freed image buffers in the heap (page faults are expensive on the build machines).
inline const bool kHeapTuned = [] {
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  return true;
}();

inline bool identical(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  return cv::norm(a, b, cv::NORM_INF) == 0.0;
}

// Image direction of a finger between two keypoints.
inline Eigen::Vector2d unit(const Eigen::Vector2d& v) {
  return v / std::max(v.norm(), 1e-12);
}

}  // namespace fj::core::test
