#include "labelling/image_convert.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace fj::ui::labelling {

QImage toQImage(const cv::Mat& mat) {
  if (mat.empty() || mat.depth() != CV_8U) return {};
  if (mat.channels() == 1) {
    QImage out(mat.cols, mat.rows, QImage::Format_Grayscale8);
    for (int y = 0; y < mat.rows; ++y) std::copy_n(mat.ptr<uchar>(y), mat.cols, out.scanLine(y));
    return out;
  }
  cv::Mat rgb;
  if (mat.channels() == 3)
    cv::cvtColor(mat, rgb, cv::COLOR_BGR2RGB);
  else if (mat.channels() == 4)
    cv::cvtColor(mat, rgb, cv::COLOR_BGRA2RGB);
  else
    return {};
  QImage out(rgb.cols, rgb.rows, QImage::Format_RGB888);
  for (int y = 0; y < rgb.rows; ++y)
    std::copy_n(rgb.ptr<uchar>(y), static_cast<std::size_t>(rgb.cols) * 3, out.scanLine(y));
  return out;
}

QImage adjustBrightnessContrast(const QImage& image, int brightness, int contrast) {
  if (image.isNull() || (brightness == 0 && contrast == 0)) return image;
  const double gain = std::pow(2.0, contrast / 50.0);
  std::array<uchar, 256> lut{};
  for (int v = 0; v < 256; ++v)
    lut[v] = static_cast<uchar>(
        std::clamp(std::lround((v - 127.5) * gain + 127.5 + brightness * 1.275), 0L, 255L));
  QImage out = image.format() == QImage::Format_Grayscale8
                   ? image.copy()
                   : image.convertToFormat(QImage::Format_RGB888);
  const int bytes = out.format() == QImage::Format_Grayscale8 ? out.width() : out.width() * 3;
  for (int y = 0; y < out.height(); ++y) {
    uchar* line = out.scanLine(y);
    for (int x = 0; x < bytes; ++x) line[x] = lut[line[x]];
  }
  return out;
}

std::vector<QImage> halfScalePyramid(const QImage& image) {
  std::vector<QImage> levels;
  if (image.format() != QImage::Format_RGB888 && image.format() != QImage::Format_Grayscale8)
    return levels;
  const int type = image.format() == QImage::Format_RGB888 ? CV_8UC3 : CV_8UC1;
  QImage prev = image;
  while (prev.width() > 512 && prev.height() > 512) {
    const cv::Mat src(prev.height(), prev.width(), type, const_cast<uchar*>(prev.constBits()),
                      static_cast<std::size_t>(prev.bytesPerLine()));
    QImage next(prev.width() / 2, prev.height() / 2, prev.format());
    cv::Mat dst(next.height(), next.width(), type, next.bits(),
                static_cast<std::size_t>(next.bytesPerLine()));
    cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);
    levels.push_back(next);
    prev = next;
  }
  return levels;
}

}  // namespace fj::ui::labelling
