// Reading images from disk and bringing them into the one pixel format the detector works on.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace fj::core {

// Smallest and largest image side the detector accepts, in px.
inline constexpr int kMinImageSide = 32;
inline constexpr int kMaxImageSide = 16384;

// Converts grey, BGRA and 16-bit images to 8-bit BGR (16-bit is scaled by 1/257). Throws
// Error(ImageUnsupported) naming `subject` for float, signed or 2-channel images and for sizes
// outside [kMinImageSide, kMaxImageSide]. Returns `image` itself (no copy) when it is already BGR8.
cv::Mat toBgr8(const cv::Mat& image, const std::string& subject);

// The 8-bit grey image of a grey, BGR or BGRA image of 8 or 16 bits (16-bit is scaled by 1/257).
// Returns `image` itself (no copy) when it is already 8-bit grey.
cv::Mat toGrey8(const cv::Mat& image);

// Reads an image file and converts it with toBgr8. Checks before decoding that the file exists, is
// not empty and, for JPEG and PNG, is not truncated (OpenCV would otherwise silently decode a
// grey-padded partial image). Throws Error(FileNotFound / FileEmpty / FileTruncated /
// FileUnreadable / ImageUnsupported) naming the path.
cv::Mat loadImage(const std::filesystem::path& path);

// Writes an image (PNG or JPEG by extension) atomically. Throws Error(WriteFailed).
void saveImage(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace fj::core
