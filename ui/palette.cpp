#include "palette.h"

#include "detector/overlay.h"

namespace fj::ui {

QColor fingerColor(core::Finger f) {
  const cv::Scalar c = core::fingerColour(f);  // BGR
  return QColor(static_cast<int>(c[2]), static_cast<int>(c[1]), static_cast<int>(c[0]));
}

}  // namespace fj::ui
