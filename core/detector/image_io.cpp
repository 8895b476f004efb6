#include "detector/image_io.h"

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>
#include <vector>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

bool startsWith(const std::string& data, std::string_view magic) {
  return data.size() >= magic.size() && std::equal(magic.begin(), magic.end(), data.begin());
}

// A JPEG ends with the EOI marker FF D9 (some writers append padding after it).
bool jpegComplete(const std::string& data) {
  const std::size_t from = data.size() > 4096 ? data.size() - 4096 : 0;
  for (std::size_t i = data.size(); i-- > from + 1;)
    if (static_cast<unsigned char>(data[i - 1]) == 0xFF &&
        static_cast<unsigned char>(data[i]) == 0xD9)
      return true;
  return false;
}

// A PNG ends with its IEND chunk.
bool pngComplete(const std::string& data) {
  const std::size_t from = data.size() > 64 ? data.size() - 64 : 0;
  return data.find("IEND", from) != std::string::npos;
}

std::string depthName(int depth) {
  switch (depth) {
    case CV_8S:
      return "8-bit signed";
    case CV_16S:
      return "16-bit signed";
    case CV_32S:
      return "32-bit integer";
    case CV_32F:
      return "32-bit float";
    case CV_64F:
      return "64-bit float";
    default:
      return "unknown depth";
  }
}

}  // namespace

cv::Mat toBgr8(const cv::Mat& image, const std::string& subject) {
  if (image.empty()) throw Error(ErrorCode::ImageUnsupported, subject, "image has no pixels");
  if (image.dims != 2)
    throw Error(ErrorCode::ImageUnsupported, subject, "image is not two-dimensional");
  if (std::min(image.cols, image.rows) < kMinImageSide ||
      std::max(image.cols, image.rows) > kMaxImageSide)
    throw Error(ErrorCode::ImageUnsupported, subject,
                "image is " + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                    " px; each side must be between " + std::to_string(kMinImageSide) + " and " +
                    std::to_string(kMaxImageSide) + " px");
  const int depth = image.depth();
  if (depth != CV_8U && depth != CV_16U)
    throw Error(ErrorCode::ImageUnsupported, subject,
                depthName(depth) + " images are not supported (8- or 16-bit unsigned only)");
  cv::Mat eight;
  if (depth == CV_16U)
    image.convertTo(eight, CV_8U, 1.0 / 257.0);
  else
    eight = image;
  switch (eight.channels()) {
    case 3:
      return eight;
    case 1: {
      cv::Mat out;
      cv::cvtColor(eight, out, cv::COLOR_GRAY2BGR);
      return out;
    }
    case 4: {
      cv::Mat out;
      cv::cvtColor(eight, out, cv::COLOR_BGRA2BGR);
      return out;
    }
    default:
      throw Error(ErrorCode::ImageUnsupported, subject,
                  std::to_string(eight.channels()) +
                      "-channel images are not supported (grey, colour or colour with alpha only)");
  }
}

cv::Mat toGrey8(const cv::Mat& image) {
  cv::Mat grey;
  if (image.channels() == 3)
    cv::cvtColor(image, grey, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, grey, cv::COLOR_BGRA2GRAY);
  else
    grey = image;
  if (grey.depth() == CV_16U)
    grey.convertTo(grey, CV_8U, 1.0 / 257.0);
  else if (grey.depth() != CV_8U)
    grey.convertTo(grey, CV_8U);
  return grey;
}

cv::Mat loadImage(const std::filesystem::path& path) {
  const std::string data = readFile(path);
  const std::string name = path.string();
  if (data.empty()) throw Error(ErrorCode::FileEmpty, name, "file is empty");
  if (startsWith(data, "\xFF\xD8\xFF")) {
    if (!jpegComplete(data))
      throw Error(ErrorCode::FileTruncated, name,
                  "JPEG file is truncated (no end-of-image marker)");
  } else if (startsWith(data, "\x89PNG\r\n\x1a\n")) {
    if (!pngComplete(data))
      throw Error(ErrorCode::FileTruncated, name, "PNG file is truncated (no IEND chunk)");
  }
  const cv::Mat buffer(1, static_cast<int>(data.size()), CV_8U, const_cast<char*>(data.data()));
  cv::Mat decoded;
  try {
    decoded = cv::imdecode(buffer, cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    decoded.release();
  }
  if (decoded.empty())
    throw Error(ErrorCode::FileUnreadable, name,
                "not a readable image (unknown format or corrupt data)");
  return toBgr8(decoded, name);
}

void saveImage(const std::filesystem::path& path, const cv::Mat& image) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg")
    throw Error(ErrorCode::WriteFailed, path.string(), "only .png and .jpg outputs are supported");
  std::vector<uchar> bytes;
  bool ok = false;
  try {
    ok = cv::imencode(ext, image, bytes);
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::WriteFailed, path.string(),
                std::string("cannot encode image: ") + e.what());
  }
  if (!ok) throw Error(ErrorCode::WriteFailed, path.string(), "cannot encode image");
  writeFileAtomically(path,
                      std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace fj::core
