// Sub-pixel measurement of a finger's centre line near one of its joints, from the finger's two
// silhouette edges in the image.
//
// Why: the detector places joints along a finger from the tip and finger-width ratios, at the
// resolution of its decimated processing image, so a joint's position across the finger is known
// to a pixel or two. For a stereo pair that error goes straight into the disparity (2 mm of depth
// per pixel at 600 mm with a 120 mm baseline). The edges of the finger, on the other hand, are
// sharp and can be located to a fraction of a pixel; the midline between them is the image of the
// finger's axis (for a round finger the bisector of the two tangent planes through the camera
// centre contains the axis), so two such lines pin the axis in 3D.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "detector/detection_result.h"
#include "detector/types.h"

namespace fj::core {

struct CentreLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();       // on the line, nearest the joint, px
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  // unit, towards the tip
  double width_px = 0.0;                                 // mean distance between the two edges, px
  int sections = 0;                                      // cross-sections that found both edges
  double residual_px = 0.0;  // RMS distance of the sections' midpoints from the line, px
  // How far the line may lie off the true centre line, px: max(residual, `edge_sigma_px`) grown by
  // the lever of the fit at the sections' anchor (sections on one side of a joint extrapolate the
  // line to it; an MCP's sections are anchored at its PIP, see measure()).
  double sigma_px = 0.0;
};

class CentreLineMeasurer {
 public:
  // `image`: the image the detection ran on (BGR8 or grey, 8-bit). An empty image, or a detection
  // without joints, makes every measurement fail.
  CentreLineMeasurer(const cv::Mat& image, const DetectionResult& detection);

  // The centre line of `finger` around its joint `kind`. Cross-sections perpendicular to the
  // detector's finger direction are taken where the finger has free edges: around the PIP on both
  // sides, proximal of the DIP (the nail's edges would compete beyond it), the middle phalanx for
  // the tip. A long finger's MCP lies inside the palm, between the webs: its line is the one
  // measured around the PIP, extended to the MCP (the thumb's, and a finger's without a PIP, along
  // the proximal phalanx from the MCP's own place). On each,
  // the strongest grey-level edge on either side of the detector's centre (0.2..0.8 finger widths
  // out) is located to sub-pixel by a parabola fit; a line is fitted to the midpoints. nullopt when
  // fewer than 3 sections found plausible edge pairs (width 0.6..1.5 of the detector's finger
  // width) or the midpoints do not lie on a line.
  // `edge_sigma_px`: the uncertainty of one section's midpoint (sub-pixel edges, ~0.25 px).
  std::optional<CentreLine> measure(Finger finger, JointKind kind,
                                    double edge_sigma_px = 0.25) const;

 private:
  cv::Mat grey_;  // CV_32F, lightly smoothed
  const DetectionResult& detection_;
};

}  // namespace fj::core
