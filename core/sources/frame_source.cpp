#include "sources/frame_source.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "detector/errors.h"
#include "detector/image_io.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

bool isIndex(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

class CameraSource final : public FrameSource {
 public:
  explicit CameraSource(CameraSettings s) : s_(std::move(s)) {}
  void open() override {
    close();
    std::string path = isIndex(s_.device) ? "/dev/video" + s_.device : s_.device;
    if (path.rfind("/dev/", 0) == 0) {
      if (::access(path.c_str(), F_OK) != 0)
        throw SourceError(SourceError::Code::NotFound, "no camera at " + path);
      if (::access(path.c_str(), R_OK | W_OK) != 0)
        throw SourceError(SourceError::Code::PermissionDenied,
                          "no permission to open " + path + " (is the user in the 'video' group?)");
    }
    const bool ok = isIndex(s_.device) ? cap_.open(std::stoi(s_.device), cv::CAP_ANY)
                                       : cap_.open(s_.device, cv::CAP_ANY);
    if (!ok || !cap_.isOpened())
      throw SourceError(SourceError::Code::OpenFailed, "cannot open camera " + s_.device);
    if (s_.width > 0) cap_.set(cv::CAP_PROP_FRAME_WIDTH, s_.width);
    if (s_.height > 0) cap_.set(cv::CAP_PROP_FRAME_HEIGHT, s_.height);
    if (s_.fps > 0) cap_.set(cv::CAP_PROP_FPS, s_.fps);
    start_ = Clock::now();
    index_ = 0;
  }
  void close() override { cap_.release(); }
  bool read(Frame& f) override {
    if (!cap_.isOpened())
      throw SourceError(SourceError::Code::Disconnected, "camera " + s_.device + " is not open");
    cv::Mat m;
    if (!cap_.read(m) || m.empty()) {
      cap_.release();
      throw SourceError(SourceError::Code::Disconnected,
                        "camera " + s_.device + " stopped delivering frames");
    }
    f.image = toBgr8(m, "camera " + s_.device);
    f.right.release();
    f.timestamp_s = std::chrono::duration<double>(Clock::now() - start_).count();
    f.index = index_++;
    return true;
  }
  std::string describe() const override {
    std::string d = "camera " + s_.device;
    if (cap_.isOpened())
      d += " " + std::to_string(static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_WIDTH))) + "x" +
           std::to_string(static_cast<int>(cap_.get(cv::CAP_PROP_FRAME_HEIGHT)));
    return d;
  }
  double nominalFps() const override {
    const double f = cap_.isOpened() ? cap_.get(cv::CAP_PROP_FPS) : 0.0;
    return f > 0 ? f : (s_.fps > 0 ? s_.fps : 30.0);
  }
  bool isLive() const override { return true; }

 private:
  CameraSettings s_;
  cv::VideoCapture cap_;
  Clock::time_point start_;
  long long index_ = 0;
};

class DualCameraSource final : public FrameSource {
 public:
  DualCameraSource(const CameraSettings& l, const CameraSettings& r) : left_(l), right_(r) {}
  void open() override {
    left_.open();
    right_.open();
  }
  void close() override {
    left_.close();
    right_.close();
  }
  bool read(Frame& f) override {
    Frame r;
    left_.read(f);
    right_.read(r);
    f.right = r.image;
    return true;
  }
  std::string describe() const override {
    return "stereo: " + left_.describe() + " + " + right_.describe();
  }
  double nominalFps() const override { return std::min(left_.nominalFps(), right_.nominalFps()); }
  bool isLive() const override { return true; }
  bool isStereo() const override { return true; }

 private:
  CameraSource left_, right_;
};

class SideBySideSource final : public FrameSource {
 public:
  explicit SideBySideSource(std::unique_ptr<FrameSource> inner) : inner_(std::move(inner)) {}
  void open() override { inner_->open(); }
  void close() override { inner_->close(); }
  bool read(Frame& f) override {
    if (!inner_->read(f)) return false;
    if (f.image.cols < 2 * kMinImageSide)
      throw SourceError(SourceError::Code::ReadFailed, "side-by-side frame is too narrow to split");
    const int half = f.image.cols / 2;
    const cv::Mat whole = f.image;
    f.image = whole(cv::Rect(0, 0, half, whole.rows)).clone();
    f.right = whole(cv::Rect(half, 0, half, whole.rows)).clone();
    return true;
  }
  std::string describe() const override { return "side-by-side stereo: " + inner_->describe(); }
  double nominalFps() const override { return inner_->nominalFps(); }
  bool isLive() const override { return inner_->isLive(); }
  bool isStereo() const override { return true; }

 private:
  std::unique_ptr<FrameSource> inner_;
};

class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(fs::path p, bool loop) : path_(std::move(p)), loop_(loop) {}
  void open() override {
    close();
    std::error_code ec;
    if (!fs::exists(path_, ec))
      throw SourceError(SourceError::Code::NotFound, "no such video file: " + path_.string());
    if (!cap_.open(path_.string(), cv::CAP_ANY) || !cap_.isOpened())
      throw SourceError(SourceError::Code::OpenFailed,
                        "cannot decode video file " + path_.string());
    fps_ = cap_.get(cv::CAP_PROP_FPS);
    if (!(fps_ > 0 && fps_ < 1000)) fps_ = 25.0;
    index_ = 0;
  }
  void close() override { cap_.release(); }
  bool read(Frame& f) override {
    if (!cap_.isOpened())
      throw SourceError(SourceError::Code::ReadFailed, "video file is not open");
    cv::Mat m;
    if (!cap_.read(m) || m.empty()) {
      if (!loop_ || index_ == 0) {
        if (index_ == 0)
          throw SourceError(SourceError::Code::Empty,
                            "video file has no frames: " + path_.string());
        return false;
      }
      cap_.set(cv::CAP_PROP_POS_FRAMES, 0);
      if (!cap_.read(m) || m.empty()) return false;
    }
    f.image = toBgr8(m, path_.string());
    f.right.release();
    f.timestamp_s = static_cast<double>(index_) / fps_;
    f.index = index_++;
    return true;
  }
  std::string describe() const override { return "video " + path_.filename().string(); }
  double nominalFps() const override { return fps_; }

 private:
  fs::path path_;
  bool loop_;
  cv::VideoCapture cap_;
  double fps_ = 25.0;
  long long index_ = 0;
};

class ImageFolderSource final : public FrameSource {
 public:
  ImageFolderSource(fs::path dir, double fps, bool loop)
      : dir_(std::move(dir)), fps_(fps > 0 ? fps : 10.0), loop_(loop) {}
  void open() override {
    std::error_code ec;
    if (!fs::is_directory(dir_, ec))
      throw SourceError(SourceError::Code::NotFound, "no such folder: " + dir_.string());
    stereo_ = fs::is_directory(dir_ / "left", ec) && fs::is_directory(dir_ / "right", ec);
    files_ = listImages(stereo_ ? dir_ / "left" : dir_);
    if (stereo_) right_files_ = listImages(dir_ / "right");
    if (files_.empty())
      throw SourceError(SourceError::Code::Empty, "no images in " + dir_.string());
    if (stereo_ && right_files_.size() != files_.size())
      throw SourceError(SourceError::Code::OpenFailed, "left/ and right/ of " + dir_.string() +
                                                           " hold different numbers of images");
    next_ = 0;
    index_ = 0;
  }
  void close() override {}
  bool read(Frame& f) override {
    if (files_.empty())
      throw SourceError(SourceError::Code::ReadFailed, "image folder is not open");
    if (next_ >= files_.size()) {
      if (!loop_) return false;
      next_ = 0;
    }
    try {
      f.image = loadImage(files_[next_]);
      f.right = stereo_ ? loadImage(right_files_[next_]) : cv::Mat();
    } catch (const Error& e) {
      ++next_;
      throw SourceError(SourceError::Code::ReadFailed, e.what());
    }
    ++next_;
    f.timestamp_s = static_cast<double>(index_) / fps_;
    f.index = index_++;
    return true;
  }
  std::string describe() const override { return "images in " + dir_.string(); }
  double nominalFps() const override { return fps_; }
  bool isStereo() const override { return stereo_; }

 private:
  fs::path dir_;
  double fps_;
  bool loop_;
  bool stereo_ = false;
  std::vector<fs::path> files_, right_files_;
  std::size_t next_ = 0;
  long long index_ = 0;
};

}  // namespace

std::vector<fs::path> listImages(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" ||
        ext == ".tiff")
      out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::unique_ptr<FrameSource> makeCameraSource(const CameraSettings& s) {
  return std::make_unique<CameraSource>(s);
}
std::unique_ptr<FrameSource> makeDualCameraSource(const CameraSettings& l,
                                                  const CameraSettings& r) {
  return std::make_unique<DualCameraSource>(l, r);
}
std::unique_ptr<FrameSource> makeSideBySideSource(std::unique_ptr<FrameSource> inner) {
  return std::make_unique<SideBySideSource>(std::move(inner));
}
std::unique_ptr<FrameSource> makeVideoFileSource(const fs::path& p, bool loop) {
  return std::make_unique<VideoFileSource>(p, loop);
}
std::unique_ptr<FrameSource> makeImageFolderSource(const fs::path& dir, double fps, bool loop) {
  return std::make_unique<ImageFolderSource>(dir, fps, loop);
}

}  // namespace fj::core
