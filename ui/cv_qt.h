// Conversions between OpenCV images and Qt images at the UI boundary.
#pragma once

#include <QImage>
#include <opencv2/core.hpp>

namespace fj::ui {

// A deep copy of a BGR8 (or grey) cv::Mat as a QImage (RGB888 / Grayscale8).
QImage toQImage(const cv::Mat& bgr);
// A deep copy of a QImage as a BGR8 cv::Mat.
cv::Mat toMat(const QImage& image);

}  // namespace fj::ui
