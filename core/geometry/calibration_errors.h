// Helpers shared by the readers of calibration files (geometry/stereo_calibration.cpp and
// stereo/calibration_io.cpp): one error shape naming the file and the key, and numbers printed
// the same way in every message.
#pragma once

#include <sstream>
#include <string>

#include "detector/errors.h"

namespace fj::core::calibration_file {

[[noreturn]] inline void fail(const std::string& subject, const std::string& key,
                              const std::string& why) {
  throw Error(ErrorCode::InvalidCalibration, subject, "key '" + key + "': " + why);
}

inline std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace fj::core::calibration_file
