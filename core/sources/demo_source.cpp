#include "sources/demo_source.h"

#include <chrono>
#include <thread>

#include "synth/generator.h"

namespace fj::core {
namespace {

using Clock = std::chrono::steady_clock;

class DemoSource final : public FrameSource {
 public:
  DemoSource(cv::Size size, double fps) : size_(size), fps_(fps > 0 ? fps : 15.0) {}
  void open() override {
    if (!scene_) scene_ = std::make_unique<DemoSequence>(size_);
    start_ = Clock::now();
    index_ = 0;
  }
  void close() override {}
  bool read(Frame& f) override {
    if (!scene_) open();
    // Paced like a camera: frame i is due at i / fps after opening.
    const auto due = start_ + std::chrono::duration_cast<Clock::duration>(
                                  std::chrono::duration<double>(index_ / fps_));
    std::this_thread::sleep_until(due);
    const double t = static_cast<double>(index_) / fps_;
    f.image = scene_->frameAt(t).image;
    f.right.release();
    f.timestamp_s = t;
    f.index = index_++;
    return true;
  }
  std::string describe() const override {
    return "demo " + std::to_string(size_.width) + "x" + std::to_string(size_.height);
  }
  double nominalFps() const override { return fps_; }
  bool isLive() const override { return true; }

 private:
  cv::Size size_;
  double fps_;
  std::unique_ptr<DemoSequence> scene_;
  Clock::time_point start_;
  long long index_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> makeDemoSource(cv::Size size, double fps) {
  return std::make_unique<DemoSource>(size, fps);
}

}  // namespace fj::core
