// Frame sources (OpenCV videoio, Qt-free). The GUI runs one on a capture thread; tests and the CLI
// use them directly.
#pragma once

#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace fj::core {

struct Frame {
  cv::Mat image;           // BGR8; the left image of a stereo source
  cv::Mat right;           // BGR8 right image of a stereo source, else empty
  double timestamp_s = 0;  // seconds since the source was opened (steady clock, or the file's rate)
  long long index = 0;     // running frame number
};

// What went wrong with a source; the UI turns the code into a translated sentence.
class SourceError : public std::runtime_error {
 public:
  enum class Code { NotFound, PermissionDenied, OpenFailed, Disconnected, ReadFailed, Empty };
  SourceError(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Code code() const noexcept { return code_; }

 private:
  Code code_;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Opens (or reopens after an error). Throws SourceError.
  virtual void open() = 0;
  virtual void close() = 0;
  // Reads the next frame. Returns false at the end of a finite, non-looping source. Throws
  // SourceError when a camera disappears or a file cannot be decoded.
  virtual bool read(Frame& frame) = 0;
  virtual std::string describe() const = 0;  // e.g. "camera /dev/video0 1280x720 @ 30 fps"
  virtual double nominalFps() const = 0;     // the rate frames should be delivered at
  virtual bool isLive() const {
    return false;
  }  // a camera paces itself; files are paced by the caller
  virtual bool isStereo() const { return false; }
};

struct CameraSettings {
  std::string device = "0";   // index ("0") or path ("/dev/video2", a URL)
  int width = 0, height = 0;  // 0 = the camera's default
  double fps = 0.0;           // 0 = the camera's default
};

// A camera through cv::VideoCapture (V4L2 on Linux).
std::unique_ptr<FrameSource> makeCameraSource(const CameraSettings& settings);
// Two cameras read one after the other, delivered as a stereo pair.
std::unique_ptr<FrameSource> makeDualCameraSource(const CameraSettings& left,
                                                  const CameraSettings& right);
// A stereo camera delivering both images side by side in one frame (left half, right half).
std::unique_ptr<FrameSource> makeSideBySideSource(std::unique_ptr<FrameSource> inner);
// A video file, optionally looping.
std::unique_ptr<FrameSource> makeVideoFileSource(const std::filesystem::path& path, bool loop);
// The images of a folder (png, jpg, jpeg, bmp, tif, tiff), in file-name order, at `fps`, optionally
// looping; a folder with left/ and right/ subfolders is replayed as stereo pairs.
std::unique_ptr<FrameSource> makeImageFolderSource(const std::filesystem::path& dir, double fps,
                                                   bool loop);

// The image files of a folder in file-name order (the same rule the folder source uses).
std::vector<std::filesystem::path> listImages(const std::filesystem::path& dir);

}  // namespace fj::core
