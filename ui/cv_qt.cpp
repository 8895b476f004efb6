#include "cv_qt.h"

#include <cstring>
#include <opencv2/imgproc.hpp>

namespace fj::ui {

QImage toQImage(const cv::Mat& m) {
  if (m.empty()) return {};
  if (m.type() == CV_8UC1) {
    QImage out(m.cols, m.rows, QImage::Format_Grayscale8);
    for (int y = 0; y < m.rows; ++y)
      std::memcpy(out.scanLine(y), m.ptr(y), static_cast<size_t>(m.cols));
    return out;
  }
  CV_Assert(m.type() == CV_8UC3);
  QImage out(m.cols, m.rows, QImage::Format_RGB888);
  for (int y = 0; y < m.rows; ++y) {
    cv::Mat row(1, m.cols, CV_8UC3, out.scanLine(y));
    cv::cvtColor(m.row(y), row, cv::COLOR_BGR2RGB);
  }
  return out;
}

cv::Mat toMat(const QImage& image) {
  if (image.isNull()) return {};
  const QImage rgb = image.convertToFormat(QImage::Format_RGB888);
  cv::Mat out(rgb.height(), rgb.width(), CV_8UC3);
  for (int y = 0; y < rgb.height(); ++y) {
    const cv::Mat row(1, rgb.width(), CV_8UC3, const_cast<uchar*>(rgb.constScanLine(y)));
    cv::cvtColor(row, out.row(y), cv::COLOR_RGB2BGR);
  }
  return out;
}

}  // namespace fj::ui
