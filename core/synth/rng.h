// Deterministic random numbers for the synthetic generator: the same seed gives the same numbers
// on every run and every platform. Only std::mt19937 (whose output the standard fixes) and
// std::seed_seq (whose mixing the standard fixes) are used; the standard distributions are not,
// because their algorithms differ between library implementations.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace fj::core {

class Rng {
 public:
  // A generator for (seed, stream): different streams of one seed are independent sequences.
  explicit Rng(std::uint64_t seed, std::uint64_t stream = 0) {
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                      static_cast<std::uint32_t>(stream), static_cast<std::uint32_t>(stream >> 32),
                      0x46a1c0deu};
    engine_.seed(seq);
  }

  std::uint32_t next() { return static_cast<std::uint32_t>(engine_()); }
  std::uint64_t next64() { return (static_cast<std::uint64_t>(next()) << 32) | next(); }

  // Uniform in [0, 1) with 53 random bits.
  double uniform() {
    const std::uint64_t a = next() >> 5, b = next() >> 6;  // 27 + 26 bits
    return (static_cast<double>(a) * 67108864.0 + static_cast<double>(b)) *
           (1.0 / 9007199254740992.0);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Integer in [lo, hi].
  int uniformInt(int lo, int hi) {
    const std::uint64_t span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<int>(static_cast<std::uint64_t>(uniform() * static_cast<double>(span)));
  }
  bool bernoulli(double p) { return uniform() < p; }
  // Gaussian by Box-Muller (one value per call; simple and portable).
  double normal(double mean = 0.0, double sd = 1.0) {
    double u1 = uniform();
    while (u1 <= 1e-300) u1 = uniform();
    const double u2 = uniform();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  // Gaussian clipped to [lo, hi] (redrawn, then clamped after 64 tries).
  double normalClipped(double mean, double sd, double lo, double hi) {
    for (int i = 0; i < 64; ++i) {
      const double v = normal(mean, sd);
      if (v >= lo && v <= hi) return v;
    }
    return std::clamp(mean, lo, hi);
  }

 private:
  std::mt19937 engine_;
};

// The independent random streams of one generated frame (or stereo pair, or board view), so that
// e.g. switching motion blur on does not change the hand or the table of that frame.
enum class RngStream : std::uint64_t {
  Hand = 1,
  Place = 2,
  Table = 3,
  Extras = 4,
  Noise = 5,
  Board = 9
};

// Stream id of `stream` for frame `index` (fits 16 streams per frame).
inline std::uint64_t streamId(std::int64_t index, RngStream stream) {
  return static_cast<std::uint64_t>(index + 1) * 16u + static_cast<std::uint64_t>(stream);
}

}  // namespace fj::core
