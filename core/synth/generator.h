// The synthetic hand generator: photorealistic-enough top-down frames of a hand lying palm-down on
// a table, with the matching empty-table frame and exact ground truth. Used for tests, the
// accuracy test on synthetic frames, timing benchmarks, the GUI's demo source and stereo tests.
//
// Determinism: frame i of a generator depends only on (options, seed, i): each frame draws from
// its own std::mt19937 stream (rng.h), per-pixel noise fields from local cv::RNG objects seeded
// from that stream; nothing depends on global state or on the order of calls.
//
// Geometry: the hand is a parametric 3D model (hand_model.h) in the table frame (mm, z up, table at
// z = 0), rendered through a PinholeCamera (geometry/pinhole_camera.h) by exact per-pixel ray
// casting with the camera's distortion (renderer.h). All 2D truth is the camera's projection of
// the 3D truth (image px, origin at the centre of the top-left pixel).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>

#include "geometry/pinhole_camera.h"
#include "synth/hand_model.h"
#include "synth/scene.h"
#include "synth/table.h"

namespace fj::core {

enum class TableChoice { Dark, Light, Mixed };

struct SynthOptions {
  cv::Size image_size{1024, 768};  // px; the default camera keeps its field of view
  std::uint64_t seed = 1;
  TableChoice table = TableChoice::Mixed;  // mixed: dark or light with equal probability
  double noise_sigma = 2.0;                // sensor noise, grey levels (per channel)
  double motion_blur_probability = 0.0;    // per frame
  double motion_blur_min_px = 5.0, motion_blur_max_px = 16.0;  // at 1024 px width (scaled)
  double partial_probability = 0.0;  // hand placed partly outside the view
  HandOptions hand;
  int supersampling = 2;                // rays per pixel side on silhouette pixels (2x2)
  std::optional<PinholeCamera> camera;  // default: defaultTopDownCamera(image_size)

  // Throws Error(InvalidOptions, "<field>", why) for sizes outside 64..8192, negative noise,
  // probabilities outside [0, 1], inconsistent ranges or a camera of another image size.
  void check() const;
  PinholeCamera effectiveCamera() const;
};

struct SynthTruth {
  bool hand_present = true;
  HandSide side = HandSide::Right;
  TableKind table = TableKind::Dark;
  double hand_length_mm = 0.0;
  double finger_width_mm = 0.0;  // middle finger across its PIP, mm
  HandPose pose;                 // hand-local frame -> table
  bool motion_blur = false;
  double motion_blur_px = 0.0, motion_blur_angle_deg = 0.0;
  std::array<bool, kGapCount> touching{};  // fingers of that gap touch
  SynthView view;                          // keypoints, gaps, finger width, fully_inside
};

struct SynthFrame {
  cv::Mat image;       // CV_8UC3 BGR, the hand on the table
  cv::Mat background;  // CV_8UC3 BGR, the same table and light without the hand, own noise
  cv::Mat part;        // CV_8U part ids of the render (hand_model.h part::), for tests and checks
  cv::Mat alpha;       // CV_32F hand coverage [0, 1] (before motion blur)
  cv::Mat shadow;      // CV_32F light reaching the table [0, 1] (1 = no shadow)
  SynthTruth truth;
};

// Independent random frames: a new hand, pose, table and light for every index.
class SynthGenerator {
 public:
  explicit SynthGenerator(const SynthOptions& options);  // validates (throws Error)
  SynthFrame frame(int index) const;
  const SynthOptions& options() const { return options_; }
  const PinholeCamera& camera() const { return rays_->camera; }

 private:
  SynthOptions options_;
  std::shared_ptr<const CameraRays> rays_;
};

// One still hand (that of SynthGenerator frame `hand_index`) over many frames: only the sensor
// noise and a sub-millimetre tremor (smooth, a few Hz, ~0.1-0.3 mm) change between frames. For
// jitter evaluation. Never motion blurred or partly outside.
class StillSequence {
 public:
  StillSequence(const SynthOptions& options, int hand_index = 0, double fps = 15.0,
                double tremor_mm = 0.15);
  SynthFrame frame(int index) const;
  // The empty-table frame (one noise realisation; frame(i).background has its own per frame).
  const cv::Mat& background() const { return background_; }

 private:
  struct Scene;
  std::shared_ptr<const Scene> scene_;
  cv::Mat background_;
  double fps_, tremor_mm_;
  std::uint64_t seed_;
};

// The GUI's demo source: a looping, deterministic scene at `size`: the empty table, then a hand
// entering from the bottom edge (partly outside at first), moving into the working area, settling,
// holding still (tiny tremor) for several seconds, moving once by more than a stability tolerance
// (~30 mm and 6 deg), holding still again, then leaving; then the empty table again. Frames are
// cheap (the hand model, its height field and the table are built once): about 10-20 ms at
// 640x480 on one core.
class DemoSequence {
 public:
  enum class Phase { Empty, Entering, Settling, Holding, Moving, Leaving };

  explicit DemoSequence(cv::Size size = {640, 480}, std::uint64_t seed = 1,
                        TableKind table = TableKind::Dark);
  // The frame at time t (seconds, any value; the script repeats every period()).
  SynthFrame frameAt(double t_seconds) const;
  Phase phaseAt(double t_seconds) const;
  double period() const;
  const cv::Mat& background() const { return background_; }
  const PinholeCamera& camera() const;

 private:
  struct Scene;
  HandPose poseAt(double t, bool& present) const;
  std::shared_ptr<const Scene> scene_;
  cv::Mat background_;
  std::uint64_t seed_;
};

std::string_view toString(DemoSequence::Phase phase);

}  // namespace fj::core
