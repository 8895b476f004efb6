// fingerjoint-bench: speed of the detector, single-threaded, per frame size and per stage, against
// the floor of one plain frame copy. Run it with `cmake --build build --target bench`.
//
// Counters: ms_per_frame (wall clock), fps, copy_ms (one cv::Mat::copyTo of the same frame,
// measured in the same benchmark just before) and x_copy = ms_per_frame / copy_ms. The goal for a
// 1024x768 frame: at most 2 ms median and at most 8 x the copy; goal_met is 1 when both hold.
// The detect benchmarks also report the detector's own stage split (pre_ms ... verify_ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <opencv2/core/utility.hpp>
#include <string>
#include <vector>

#include "bench_frames.h"
#include "detector/detector.h"
#include "detector/joints.h"
#include "detector/verification.h"

namespace fj::bench {
namespace {

using Clock = std::chrono::steady_clock;

const std::vector<cv::Size> kSizes = {{640, 480}, {1024, 768}, {1280, 960}};

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// Median cost of one copy of `frame` into a preallocated Mat (the floor nothing can beat).
double copyMs(const cv::Mat& frame) {
  cv::Mat dst(frame.size(), frame.type());
  std::vector<double> t;
  for (int i = 0; i < 101; ++i) {
    const auto a = Clock::now();
    frame.copyTo(dst);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
    t.push_back(msBetween(a, Clock::now()));
  }
  std::nth_element(t.begin(), t.begin() + 50, t.end());
  return t[50];
}

void setFrameCounters(benchmark::State& state, double total_ms, double copy_ms, bool goal) {
  const double iters = static_cast<double>(state.iterations());
  const double ms = total_ms / std::max(1.0, iters);
  state.counters["ms_per_frame"] = ms;
  state.counters["fps"] = ms > 0 ? 1000.0 / ms : 0.0;
  state.counters["copy_ms"] = copy_ms;
  state.counters["x_copy"] = copy_ms > 0 ? ms / copy_ms : 0.0;
  if (goal) state.counters["goal_met"] = (ms <= 2.0 && ms <= 8.0 * copy_ms) ? 1.0 : 0.0;
}

void BM_Copy(benchmark::State& state, const BenchFrame& f) {
  cv::Mat dst(f.frame.size(), f.frame.type());
  const auto t0 = Clock::now();
  for (auto _ : state) {
    f.frame.copyTo(dst);
    benchmark::DoNotOptimize(dst.data);
    benchmark::ClobberMemory();
  }
  const double total = msBetween(t0, Clock::now());
  state.counters["ms_per_frame"] =
      total / std::max<double>(1.0, static_cast<double>(state.iterations()));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                          static_cast<int64_t>(f.frame.total() * f.frame.elemSize()));
  state.SetLabel(f.source);
}

void BM_Detect(benchmark::State& state, const BenchFrame& f) {
  core::Detector detector;
  if (!f.background.empty()) detector.setBackground(f.background);
  core::DetectionResult probe = detector.detect(f.frame);  // warms the background cache
  const double copy_ms = copyMs(f.frame);
  core::StageTimes sum;
  const auto t0 = Clock::now();
  for (auto _ : state) {
    core::DetectionResult r = detector.detect(f.frame);
    sum.preprocessing_ms += r.timing.preprocessing_ms;
    sum.centre_rotation_ms += r.timing.centre_rotation_ms;
    sum.tips_gaps_ms += r.timing.tips_gaps_ms;
    sum.joints_ms += r.timing.joints_ms;
    sum.verification_ms += r.timing.verification_ms;
    benchmark::DoNotOptimize(r);
  }
  const double total = msBetween(t0, Clock::now());
  setFrameCounters(state, total, copy_ms, f.frame.cols == 1024 && f.frame.rows == 768);
  const double n = std::max<double>(1.0, static_cast<double>(state.iterations()));
  state.counters["pre_ms"] = sum.preprocessing_ms / n;
  state.counters["centre_ms"] = sum.centre_rotation_ms / n;
  state.counters["tips_ms"] = sum.tips_gaps_ms / n;
  state.counters["joints_ms"] = sum.joints_ms / n;
  state.counters["verify_ms"] = sum.verification_ms / n;
  state.SetLabel(f.source + ", " + std::string(core::toString(probe.status)));
}

// Inputs of every stage, from one traced detection.
struct StageInputs {
  core::DetectorOptions options;
  core::DetectionTrace trace;
  core::JointsResult joints;
  core::RateOfChangeLut lut;
  int scale = 1;
  bool complete = false;  // every stage ran
};

StageInputs traceFrame(const BenchFrame& f) {
  StageInputs in;
  core::Detector detector(in.options);
  if (!f.background.empty()) detector.setBackground(f.background);
  const core::DetectionResult r = detector.detect(f.frame, &in.trace);
  in.scale = r.processing_scale;
  in.lut = core::RateOfChangeLut(in.options.segmentation);
  in.complete = in.trace.tips_gaps.valid;
  if (in.complete)
    in.joints = core::placeJoints(in.trace.tips_gaps, in.trace.frame, in.trace.grey, in.options.joints);
  return in;
}

enum class Stage { Preprocessing, CentreRotation, TipsGaps, Joints, Verification };

void BM_Stage(benchmark::State& state, const BenchFrame& f, Stage stage) {
  const StageInputs in = traceFrame(f);
  if (!in.complete) {
    state.SkipWithError("the detector does not reach the joints on this frame");
    return;
  }
  const core::DetectorOptions& o = in.options;
  const double copy_ms = copyMs(f.frame);
  const auto t0 = Clock::now();
  for (auto _ : state) {
    switch (stage) {
      case Stage::Preprocessing: {
        // Decimation and segmentation against the (cached) table model of the traced frame.
        cv::Mat small = core::decimate(f.frame, in.scale);
        core::SegmentationResult seg =
            core::segmentHand(small, in.trace.table, in.lut, o.segmentation);
        benchmark::DoNotOptimize(seg);
        break;
      }
      case Stage::CentreRotation: {
        core::HandFrame hf = core::estimateHandFrame(in.trace.segmentation, o.hand_frame);
        benchmark::DoNotOptimize(hf);
        break;
      }
      case Stage::TipsGaps: {
        core::TipsGaps tg = core::findTipsAndGaps(in.trace.small, in.trace.segmentation,
                                                  in.trace.frame, o.tips_gaps, o.hand_frame);
        benchmark::DoNotOptimize(tg);
        break;
      }
      case Stage::Joints: {
        core::JointsResult j = core::placeJoints(in.trace.tips_gaps, in.trace.frame, in.trace.grey, o.joints);
        benchmark::DoNotOptimize(j);
        break;
      }
      case Stage::Verification: {
        std::vector<core::Reason> v =
            core::verifyHand(in.joints, in.trace.frame, in.trace.segmentation, o.verification);
        benchmark::DoNotOptimize(v);
        break;
      }
    }
  }
  setFrameCounters(state, msBetween(t0, Clock::now()), copy_ms, false);
  state.SetLabel(f.source);
}

// Cycles through every photo of a set, one detector per background (as one per session). The
// photos are loaded on first use, so that a filtered run does not pay for them.
void BM_DetectRealPhotos(benchmark::State& state, const std::string& set) {
  static std::map<std::string, std::vector<BenchFrame>> loaded;
  if (!loaded.count(set)) {
    try {
      loaded[set] = realPhotos(set);
    } catch (const std::exception& e) {
      loaded[set] = {};
      std::cerr << "fingerjoint-bench: cannot read the real photos of " << set << ": " << e.what()
                << "\n";
    }
  }
  const std::vector<BenchFrame>& frames = loaded[set];
  if (frames.empty()) {
    state.SkipWithError("the real photos could not be read");
    return;
  }
  std::map<const void*, core::Detector> detectors;  // keyed by the background's pixels
  std::vector<core::Detector*> per_frame;
  for (const BenchFrame& f : frames) {
    core::Detector& d =
        detectors[f.background.empty() ? nullptr : static_cast<const void*>(f.background.data)];
    if (!f.background.empty() && !d.hasBackground()) d.setBackground(f.background);
    per_frame.push_back(&d);
  }
  for (std::size_t i = 0; i < frames.size(); ++i)
    benchmark::DoNotOptimize(per_frame[i]->detect(frames[i].frame));
  const double copy_ms = copyMs(frames.front().frame);
  std::size_t i = 0;
  const auto t0 = Clock::now();
  for (auto _ : state) {
    core::DetectionResult r = per_frame[i]->detect(frames[i].frame);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % frames.size();
  }
  setFrameCounters(state, msBetween(t0, Clock::now()), copy_ms, false);
  state.SetLabel(std::to_string(frames.size()) + " photos " +
                 std::to_string(frames.front().frame.cols) + "x" +
                 std::to_string(frames.front().frame.rows) +
                 (frames.front().background.empty() ? ", table estimated" : ", stored tables"));
}

}  // namespace
}  // namespace fj::bench

int main(int argc, char** argv) {
  using namespace fj::bench;
  cv::setNumThreads(0);  // single-threaded: OpenCV runs every function on the calling thread
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::vector<BenchFrame> sized;  // copied into the registered benchmarks
  for (const cv::Size& s : kSizes) sized.push_back(makeSizedFrame(s));
  std::cerr << "fingerjoint-bench: sized frames: " << sized.front().source << "\n";
  for (const BenchFrame& f : sized) {
    benchmark::RegisterBenchmark(("copy/" + f.name).c_str(), BM_Copy, f)
        ->UseRealTime()
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("detect/" + f.name).c_str(), BM_Detect, f)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
    const std::pair<const char*, Stage> stages[] = {{"preprocessing", Stage::Preprocessing},
                                                    {"centre_rotation", Stage::CentreRotation},
                                                    {"tips_gaps", Stage::TipsGaps},
                                                    {"joints", Stage::Joints},
                                                    {"verification", Stage::Verification}};
    for (const auto& [name, stage] : stages)
      benchmark::RegisterBenchmark(("stage_" + std::string(name) + "/" + f.name).c_str(), BM_Stage,
                                   f, stage)
          ->UseRealTime()
          ->Unit(benchmark::kMicrosecond);
  }
  for (const std::string set : {"11k_dorsal_darktable", "11k_dorsal"}) {
    std::error_code ec;
    if (!std::filesystem::exists(dataDir() / set / "boxes.json", ec)) {
      std::cerr << "fingerjoint-bench: real photos not found in " << (dataDir() / set).string()
                << ": skipping the real-photo benchmark (set FJ_DATA_DIR)\n";
      continue;
    }
    benchmark::RegisterBenchmark(("detect_real/" + set).c_str(), BM_DetectRealPhotos, set)
        ->UseRealTime()
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
