// Colours of the UI: the Okabe-Ito palette, distinguishable for the common colour-vision
// deficiencies; the same finger colours as core's overlay.
#pragma once

#include <QColor>

#include "detector/types.h"

namespace fj::ui {

QColor fingerColor(core::Finger f);
inline const QColor kBlue{0, 114, 178};
inline const QColor kOrange{230, 159, 0};
inline const QColor kSkyBlue{86, 180, 233};
inline const QColor kGreen{0, 158, 115};
inline const QColor kYellow{240, 228, 66};
inline const QColor kVermillion{213, 94, 0};
inline const QColor kPurple{204, 121, 167};

}  // namespace fj::ui
