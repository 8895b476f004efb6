// Smooth value noise for textures (skin mottling, table cloth, sleeves): a random lattice of
// Gaussian values with cubic (Hermite) interpolation, repeating every `size` lattice cells.
// Deterministic for a seed.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "synth/rng.h"

namespace fj::core {

class ValueNoise {
 public:
  ValueNoise() = default;
  // `scale_mm`: lattice spacing (the size of the blobs), `size`: lattice cells per period.
  ValueNoise(std::uint64_t seed, double scale_mm, int size = 64)
      : size_(size), inv_(1.0 / scale_mm) {
    Rng rng(seed, 0x6e6f697365ull);
    values_.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size));
    for (float& v : values_) v = static_cast<float>(rng.normal());
  }

  // About N(0, 0.6) distributed, smooth in x and y (mm).
  float at(double x, double y) const {
    if (values_.empty()) return 0.0f;
    const double fx = x * inv_, fy = y * inv_;
    const double ix = std::floor(fx), iy = std::floor(fy);
    const float tx = static_cast<float>(fx - ix), ty = static_cast<float>(fy - iy);
    const int x0 = wrap(static_cast<long long>(ix)), y0 = wrap(static_cast<long long>(iy));
    const int x1 = (x0 + 1) % size_, y1 = (y0 + 1) % size_;
    const float sx = tx * tx * (3.0f - 2.0f * tx), sy = ty * ty * (3.0f - 2.0f * ty);
    const float a = v(x0, y0) + (v(x1, y0) - v(x0, y0)) * sx;
    const float b = v(x0, y1) + (v(x1, y1) - v(x0, y1)) * sx;
    return a + (b - a) * sy;
  }

 private:
  int wrap(long long i) const {
    const long long m = i % size_;
    return static_cast<int>(m < 0 ? m + size_ : m);
  }
  float v(int x, int y) const { return values_[static_cast<std::size_t>(y * size_ + x)]; }

  int size_ = 1;
  double inv_ = 1.0;
  std::vector<float> values_;
};

}  // namespace fj::core
