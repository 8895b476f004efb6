#include "synth/table.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>

#include "synth/noise.h"

namespace fj::core {

std::string_view toString(TableKind kind) {
  return kind == TableKind::Dark ? "dark" : "light";
}

namespace {

cv::Mat noiseField(cv::Size size, std::uint64_t seed) {
  cv::Mat n(size, CV_32F);
  cv::RNG rng(seed | 1u);
  rng.fill(n, cv::RNG::NORMAL, 0.0, 1.0);
  return n;
}

}  // namespace

TableScene makeTableScene(Rng& rng, TableKind kind, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi, double texel_mm) {
  TableScene t;
  t.kind = kind;
  t.texel_mm = texel_mm;
  t.origin = lo;
  const int cols = std::max(4, static_cast<int>(std::ceil((hi.x() - lo.x()) / texel_mm)) + 2);
  const int rows = std::max(4, static_cast<int>(std::ceil((hi.y() - lo.y()) / texel_mm)) + 2);
  const cv::Size size(cols, rows);
  const bool dark = kind == TableKind::Dark;
  t.base_grey = dark ? rng.uniform(20.0, 60.0) : rng.uniform(200.0, 245.0);
  // Colour tint of the cloth / paper.
  cv::Vec3f tint(1, 1, 1);
  if (dark) {
    const int family = rng.uniformInt(0, 4);
    const double a = rng.uniform(0.04, 0.16);
    switch (family) {
      case 0:
        tint = {1.0f, 1.0f, 1.0f};
        break;  // neutral
      case 1:
        tint = {static_cast<float>(1 + a), 1.0f, static_cast<float>(1 - a)};
        break;  // blue
      case 2:
        tint = {1.0f, static_cast<float>(1 + a), 1.0f};
        break;  // green
      case 3:
        tint = {static_cast<float>(1 - a), 1.0f, static_cast<float>(1 + a)};
        break;  // brown
      default:
        tint = {static_cast<float>(1 + a), static_cast<float>(1 - a), 1.0f};
        break;
    }
  } else {
    const double a = rng.uniform(-0.025, 0.025);
    tint = {static_cast<float>(1 - a), 1.0f, static_cast<float>(1 + a)};
  }
  const std::uint64_t s1 = rng.next64(), s2 = rng.next64(), s3 = rng.next64();
  const double weave_mm = rng.uniform(0.9, 1.6);
  const bool laminate = !dark && rng.bernoulli(0.5);
  const double grain_angle = rng.uniform(0.0, std::numbers::pi);

  cv::Mat fine = noiseField(size, s1);
  cv::GaussianBlur(fine, fine, cv::Size(), 0.7);
  cv::Mat fib_a = noiseField(size, s2), fib_b;
  cv::Mat structure;
  if (dark) {
    // Fibres along both weave directions and the weave itself.
    cv::blur(fib_a, fib_b, cv::Size(1, 7));
    cv::blur(fib_a, fib_a, cv::Size(7, 1));
    std::vector<float> sx(cols), sy(rows);
    for (int c = 0; c < cols; ++c)
      sx[c] = static_cast<float>(std::sin(2 * std::numbers::pi * c * texel_mm / weave_mm));
    for (int r = 0; r < rows; ++r)
      sy[r] = static_cast<float>(std::sin(2 * std::numbers::pi * r * texel_mm / weave_mm));
    structure.create(size, CV_32F);
    for (int r = 0; r < rows; ++r) {
      float* S = structure.ptr<float>(r);
      const float* A = fib_a.ptr<float>(r);
      const float* B = fib_b.ptr<float>(r);
      for (int c = 0; c < cols; ++c) {
        const float weave = sx[c] * sy[r];
        S[c] = 0.09f * fine.ptr<float>(r)[c] + 0.05f * weave + 0.14f * (weave > 0 ? A[c] : B[c]);
      }
    }
  } else if (laminate) {
    // Wood-like grain: noise stretched along a direction.
    const int len = 41;
    cv::Mat k = cv::Mat::zeros(len, len, CV_32F);
    const cv::Point2d c(len / 2.0, len / 2.0);
    const cv::Point2d d(std::cos(grain_angle) * len / 2.0, std::sin(grain_angle) * len / 2.0);
    cv::line(k, c - d, c + d, cv::Scalar(1.0), 1, cv::LINE_AA);
    k /= cv::sum(k)[0];
    cv::filter2D(fib_a, fib_a, -1, k);
    structure = 0.006f * fine + 0.05f * fib_a;
  } else {
    structure = 0.008f * fine + 0.01f * fib_a;
  }
  // Low-frequency blotches (computed coarse, then enlarged).
  const ValueNoise blotch(s3, dark ? 30.0 : 45.0);
  const int cc = cols / 16 + 2, cr = rows / 16 + 2;
  cv::Mat low(cr, cc, CV_32F);
  for (int r = 0; r < cr; ++r)
    for (int c = 0; c < cc; ++c)
      low.at<float>(r, c) = blotch.at(c * 16 * texel_mm, r * 16 * texel_mm);
  cv::resize(low, low, cv::Size(cc * 16, cr * 16), 0, 0, cv::INTER_LINEAR);
  low = low(cv::Rect(0, 0, cols, rows));
  const float amp_low = dark ? 0.06f : 0.015f;
  cv::Mat rel = 1.0f + structure + amp_low * low;
  cv::Mat chans[3];
  for (int ch = 0; ch < 3; ++ch) chans[ch] = rel * static_cast<float>(t.base_grey * tint[ch]);
  cv::merge(chans, 3, t.texture);

  // Light.
  t.exposure = rng.uniform(0.93, 1.04);
  t.gradient = rng.uniform(-0.07, 0.07);
  const double ga = rng.uniform(0.0, 2.0 * std::numbers::pi);
  t.gradient_dir = {std::cos(ga), std::sin(ga)};
  t.gradient_centre = 0.5 * (lo + hi);
  t.vignetting = rng.uniform(0.06, 0.22);
  const double elevation = rng.uniform(55.0, 80.0) * std::numbers::pi / 180.0;
  const double azimuth = rng.uniform(0.0, 2.0 * std::numbers::pi);
  t.shading.light_table = {std::cos(elevation) * std::cos(azimuth),
                           std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
  t.shading.ambient = rng.uniform(0.32, 0.42);
  t.shadow_strength = rng.uniform(0.22, 0.42);
  t.ao_strength = rng.uniform(0.10, 0.2);
  t.penumbra_mm = rng.uniform(1.5, 4.0);
  return t;
}

cv::Mat tableAlbedo(const TableScene& table, const CameraRays& rays) {
  cv::Mat map(rays.table_xy.size(), CV_32FC2);
  const float ox = static_cast<float>(table.origin.x()), oy = static_cast<float>(table.origin.y());
  const float inv = static_cast<float>(1.0 / table.texel_mm);
  for (int r = 0; r < map.rows; ++r) {
    const cv::Vec2f* T = rays.table_xy.ptr<cv::Vec2f>(r);
    cv::Vec2f* M = map.ptr<cv::Vec2f>(r);
    for (int c = 0; c < map.cols; ++c) {
      if (std::isnan(T[c][0]))
        M[c] = {-1e4f, -1e4f};
      else
        M[c] = {(T[c][0] - ox) * inv, (T[c][1] - oy) * inv};
    }
  }
  cv::Mat out;
  cv::remap(table.texture, out, map, cv::noArray(), cv::INTER_LINEAR, cv::BORDER_REFLECT_101);
  return out;
}

cv::Mat lightField(const TableScene& table, const CameraRays& rays) {
  const cv::Size size = rays.table_xy.size();
  cv::Mat L(size, CV_32F);
  const double cu = 0.5 * (size.width - 1), cv_ = 0.5 * (size.height - 1);
  const double inv_r2 = 1.0 / (cu * cu + cv_ * cv_);
  for (int r = 0; r < size.height; ++r) {
    const cv::Vec2f* T = rays.table_xy.ptr<cv::Vec2f>(r);
    float* out = L.ptr<float>(r);
    for (int c = 0; c < size.width; ++c) {
      const double du = c - cu, dv = r - cv_;
      const double vig = 1.0 - table.vignetting * (du * du + dv * dv) * inv_r2;
      double grad = 1.0;
      if (!std::isnan(T[c][0])) {
        const Eigen::Vector2d p(T[c][0], T[c][1]);
        grad += table.gradient * (p - table.gradient_centre).dot(table.gradient_dir) / 100.0;
      }
      out[c] = static_cast<float>(table.exposure * grad * vig);
    }
  }
  return L;
}

void viewFootprint(const CameraRays& rays, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = Eigen::Vector2d(1e9, 1e9);
  hi = Eigen::Vector2d(-1e9, -1e9);
  const int W = rays.table_xy.cols, H = rays.table_xy.rows;
  for (int i = 0; i <= 8; ++i) {
    const int u = (W - 1) * i / 8, v = (H - 1) * i / 8;
    for (const cv::Point& p :
         {cv::Point(u, 0), cv::Point(u, H - 1), cv::Point(0, v), cv::Point(W - 1, v)}) {
      const cv::Vec2f t = rays.table_xy.at<cv::Vec2f>(p);
      if (std::isnan(t[0])) continue;
      lo = lo.cwiseMin(Eigen::Vector2d(t[0], t[1]));
      hi = hi.cwiseMax(Eigen::Vector2d(t[0], t[1]));
    }
  }
}

}  // namespace fj::core
