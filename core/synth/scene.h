// Building blocks shared by the mono, sequence, demo and stereo generators: placing a hand in the
// view, building its height field for the visible region, measuring the ground truth of one camera
// and compositing hand, shadow, table, light, blur and noise into an 8-bit frame.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "geometry/pinhole_camera.h"
#include "synth/hand_model.h"
#include "synth/height_field.h"
#include "synth/renderer.h"
#include "synth/table.h"

namespace fj::core {

// Ground truth of one keypoint or gap in one camera.
struct SynthKeypoint {
  Eigen::Vector3d table_mm = Eigen::Vector3d::Zero();  // table frame
  Eigen::Vector2d px = Eigen::Vector2d::Zero();        // image px
  int visibility = 0;  // 2 inside the image and not covered, 1 inside but covered, 0 outside
};
// Gaps: `table_mm` lies on the table (z = 0). visibility 2: the deepest visible table point
// between the two fingers, measured in the rendered image; 1: the fingers touch there, so the web
// apex of the model (hidden under the fingers) is given; 0: outside the image.
using SynthGap = SynthKeypoint;

// What one camera sees of the hand.
struct SynthView {
  std::array<SynthKeypoint, kHandKeypointCount> keypoints;
  std::array<SynthGap, kGapCount> gaps;
  double finger_width_px = 0.0;  // middle finger across its PIP, image px
  bool fully_inside = false;     // no part of the hand (forearm excluded) leaves the image
};

// Height-field cells per pixel footprint: the footprint channel keeps silhouettes sub-cell exact,
// so the grid may be a little coarser than the pixels.
inline constexpr double kFieldCellPerPixel = 1.25;

// mm per px on the table plane near the image centre.
double pixelFootprintMm(const PinholeCamera& camera);

// Random pose of the hand: fingers pointing away from a random image edge (`edge` 0 bottom,
// 1 top, 2 left, 3 right, -1 random) within +-35 deg, the forearm leaving the image through that
// edge side. With `partial` the hand is placed partly outside the view; otherwise fully inside all
// `cameras` when possible (up to 400 tries; the last try is returned when none fits).
HandPose placeHand(Rng& rng, const HandModel& hand, const std::vector<const CameraRays*>& cameras,
                   bool partial, int edge = -1);

// Local-frame box of the hand, its forearm up to `forearm_mm` proximal of the wrist.
void handExtent(const HandModel& hand, double forearm_mm, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

// Height field for the part of the hand the cameras can see with the hand at `pose`.
HeightField visibleHeightField(const HandModel& hand, const HandPose& pose,
                               const std::vector<const CameraRays*>& cameras, double cell_mm);

// Truth for one camera from the model (keypoints, analytic finger width) and the rendered layer
// (visibility, gaps, fully_inside).
SynthView measureView(const HandModel& hand, const HandPose& pose, const PinholeCamera& camera,
                      const HandLayer& layer);

// An anti-aliased linear motion-blur kernel of `length_px` at `angle_rad` (sums to 1).
cv::Mat motionKernel(double length_px, double angle_rad);

// light * (table * shadow * (1 - alpha) + colour), CV_32FC3. With a non-empty `kernel` the hand's
// colour, coverage and shadow are blurred by it first (a hand moving over a still table).
cv::Mat composite(const cv::Mat& table_albedo, const cv::Mat& light, const HandLayer& layer,
                  const cv::Mat& kernel = cv::Mat());

// Camera optics (Gaussian, sigma 0.6 px) and sensor noise (Gaussian per channel, `sigma` grey
// levels, from a local cv::RNG seeded with `noise_seed`), rounded to 8 bits.
cv::Mat finishImage(const cv::Mat& clean, double sigma, std::uint64_t noise_seed);

}  // namespace fj::core
