#include "detector/background.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "detector/errors.h"
#include "detector/image_io.h"

namespace fj::core {

void BackgroundAccumulator::add(const cv::Mat& frame) {
  const cv::Mat bgr = toBgr8(frame, "background frame");
  if (count_ > 0 && bgr.size() != sum_.size())
    throw Error(ErrorCode::SizeMismatch, "background frame",
                "frame is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                    " px but earlier frames were " + std::to_string(sum_.cols) + "x" +
                    std::to_string(sum_.rows) + " px");
  cv::Mat f;
  bgr.convertTo(f, CV_64FC3);
  if (count_ == 0) {
    sum_ = f.clone();
    sum_sq_ = f.mul(f);
  } else {
    sum_ += f;
    sum_sq_ += f.mul(f);
  }
  ++count_;
}

cv::Mat BackgroundAccumulator::mean() const {
  if (count_ == 0) return {};
  cv::Mat out;
  sum_.convertTo(out, CV_8UC3, 1.0 / count_);
  return out;
}

double BackgroundAccumulator::noiseSigma() const {
  if (count_ < 2) return 0.0;
  const cv::Mat mean = sum_ / count_;
  cv::Mat var = sum_sq_ / count_ - mean.mul(mean);
  cv::max(var, 0.0, var);
  cv::Mat sd;
  cv::sqrt(var, sd);
  const cv::Scalar m = cv::mean(sd);
  return (m[0] + m[1] + m[2]) / 3.0;
}

void BackgroundAccumulator::reset() {
  sum_.release();
  sum_sq_.release();
  count_ = 0;
}

namespace {

struct Sample {
  float x, y;  // normalised to [-1, 1]
  float v[3];
};

Eigen::Matrix<double, 6, 1> basis(double x, double y) {
  Eigen::Matrix<double, 6, 1> b;
  b << 1.0, x, y, x * x, x * y, y * y;
  return b;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

TableModel estimateTableFromBorder(const cv::Mat& small_bgr, double border_fraction) {
  CV_Assert(small_bgr.type() == CV_8UC3 && !small_bgr.empty());
  const int w = small_bgr.cols, h = small_bgr.rows;
  const int band = std::max(2, static_cast<int>(std::lround(border_fraction * std::min(w, h))));
  const double sx = 2.0 / std::max(1, w - 1), sy = 2.0 / std::max(1, h - 1);

  // Subsample the band so the fit costs the same on every frame size.
  const int step = std::max(1, (2 * (w + h) * band) / 6000);
  std::vector<Sample> samples;
  samples.reserve(static_cast<std::size_t>(2 * (w + h) * band / step + 16));
  auto push = [&](int x, int y, const cv::Vec3b& px) {
    samples.push_back(
        {static_cast<float>(x * sx - 1.0),
         static_cast<float>(y * sy - 1.0),
         {static_cast<float>(px[0]), static_cast<float>(px[1]), static_cast<float>(px[2])}});
  };
  for (int y = 0; y < h; ++y) {
    const auto* row = small_bgr.ptr<cv::Vec3b>(y);
    if (y < band || y >= h - band) {
      for (int x = y % step; x < w; x += step) push(x, y, row[x]);
    } else {
      for (int x = y % step; x < band; x += step) push(x, y, row[x]);
      for (int x = w - band + (y % step); x < w; x += step) push(x, y, row[x]);
    }
  }

  // Robust fit: the forearm and its shadow cover part of the border. Start from the median
  // (breakdown point 50%), then refit the quadratic surface on the inliers three times.
  std::vector<char> inlier(samples.size(), 1);
  std::array<Eigen::Matrix<double, 6, 1>, 3> coef;
  std::array<double, 3> sigma{};
  for (int c = 0; c < 3; ++c) {
    std::vector<double> vals;
    vals.reserve(samples.size());
    for (const auto& s : samples) vals.push_back(s.v[c]);
    coef[c].setZero();
    coef[c][0] = median(vals);
  }
  for (int iter = 0; iter < 4; ++iter) {
    // Residual scale per channel from the current model (median absolute deviation).
    for (int c = 0; c < 3; ++c) {
      std::vector<double> res;
      res.reserve(samples.size());
      for (const auto& s : samples) res.push_back(std::abs(s.v[c] - basis(s.x, s.y).dot(coef[c])));
      sigma[c] = std::max(1.0, 1.4826 * median(res));
    }
    for (std::size_t i = 0; i < samples.size(); ++i) {
      bool ok = true;
      for (int c = 0; c < 3 && ok; ++c)
        ok = std::abs(samples[i].v[c] - basis(samples[i].x, samples[i].y).dot(coef[c])) <
             3.0 * sigma[c] + 2.0;
      inlier[i] = ok;
    }
    Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
    std::array<Eigen::Matrix<double, 6, 1>, 3> atb;
    for (auto& v : atb) v.setZero();
    std::size_t n = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (!inlier[i]) continue;
      const auto b = basis(samples[i].x, samples[i].y);
      ata.noalias() += b * b.transpose();
      for (int c = 0; c < 3; ++c) atb[c] += b * samples[i].v[c];
      ++n;
    }
    if (n < 24) break;  // too few table pixels: keep the median model
    ata += 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(ata);
    for (int c = 0; c < 3; ++c) coef[c] = solver.solve(atb[c]);
  }

  TableModel model;
  model.estimated = true;
  model.noise_sigma = (sigma[0] + sigma[1] + sigma[2]) / 3.0;
  model.image.create(h, w, CV_8UC3);
  // Evaluate the surface: quadratic in x for each row (coefficients depend on y).
  for (int y = 0; y < h; ++y) {
    const double ny = y * sy - 1.0;
    auto* row = model.image.ptr<cv::Vec3b>(y);
    std::array<std::array<double, 3>, 3> poly{};  // per channel: a + b x + c x^2
    for (int c = 0; c < 3; ++c) {
      const auto& k = coef[c];
      poly[c] = {k[0] + k[2] * ny + k[5] * ny * ny, k[1] + k[4] * ny, k[3]};
    }
    for (int x = 0; x < w; ++x) {
      const double nx = x * sx - 1.0;
      for (int c = 0; c < 3; ++c)
        row[x][c] = cv::saturate_cast<uchar>(poly[c][0] + nx * (poly[c][1] + nx * poly[c][2]));
    }
  }
  return model;
}

}  // namespace fj::core
