// Typed errors thrown by core. Each names the file or field concerned so that a caller can tell the
// user what to fix; the UI translates the code and shows the subject.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace fj::core {

enum class ErrorCode {
  FileNotFound,        // the path does not exist
  FileEmpty,           // the file has zero bytes
  FileTruncated,       // the file ends before its format says it should
  FileUnreadable,      // the file exists but cannot be read or decoded
  ImageUnsupported,    // pixel format, depth or size the detector cannot work with
  SizeMismatch,        // two images that must match (frame and background) do not
  InvalidOptions,      // a parameter is out of range or an options file is malformed
  InvalidLabels,       // a labels (COCO) file violates the format
  InvalidCalibration,  // a calibration file is inconsistent
  WriteFailed          // an output file could not be written
};

std::string_view toString(ErrorCode code);

class Error : public std::runtime_error {
 public:
  // subject: the file path or field name the error is about (may be empty).
  Error(ErrorCode code, std::string subject, const std::string& message);

  ErrorCode code() const noexcept { return code_; }
  const std::string& subject() const noexcept { return subject_; }

 private:
  ErrorCode code_;
  std::string subject_;
};

}  // namespace fj::core
