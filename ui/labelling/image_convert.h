// cv::Mat -> QImage at the labelling library's boundary (kept local: the library depends on no
// other UI target).
#pragma once

#include <QImage>
#include <opencv2/core.hpp>
#include <vector>

namespace fj::ui::labelling {

// A deep copy of an 8-bit BGR, BGRA or grey cv::Mat as a QImage (RGB888 / Grayscale8); a null
// QImage for any other format.
QImage toQImage(const cv::Mat& mat);

// The same image with display-only brightness (-100..100, added to the grey levels) and contrast
// (-100..100, a factor of 2^(c/50) around mid-grey) applied; `image` itself when both are 0.
QImage adjustBrightnessContrast(const QImage& image, int brightness, int contrast);

// Halved copies of an RGB888 or Grayscale8 image, each half the size of the one before (area
// averaging), down to a side of about 256 px: drawing from the nearest level keeps zooming out
// over a large camera frame fast and smooth.
std::vector<QImage> halfScalePyramid(const QImage& image);

}  // namespace fj::ui::labelling
