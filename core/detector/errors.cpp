#include "detector/errors.h"

namespace fj::core {

std::string_view toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::FileNotFound:
      return "file_not_found";
    case ErrorCode::FileEmpty:
      return "file_empty";
    case ErrorCode::FileTruncated:
      return "file_truncated";
    case ErrorCode::FileUnreadable:
      return "file_unreadable";
    case ErrorCode::ImageUnsupported:
      return "image_unsupported";
    case ErrorCode::SizeMismatch:
      return "size_mismatch";
    case ErrorCode::InvalidOptions:
      return "invalid_options";
    case ErrorCode::InvalidLabels:
      return "invalid_labels";
    case ErrorCode::InvalidCalibration:
      return "invalid_calibration";
    case ErrorCode::WriteFailed:
      return "write_failed";
  }
  return "unknown";
}

namespace {
std::string compose(const std::string& subject, const std::string& message) {
  if (subject.empty()) return message;
  std::string out;
  out.reserve(subject.size() + 2 + message.size());
  out.append(subject).append(": ").append(message);
  return out;
}
}  // namespace

Error::Error(ErrorCode code, std::string subject, const std::string& message)
    : std::runtime_error(compose(subject, message)), code_(code), subject_(std::move(subject)) {}

}  // namespace fj::core
