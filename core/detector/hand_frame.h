// Stage 2: centre and rotation of the hand by PCA, with the forearm cut off at the wrist.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "detector/detector_options.h"
#include "detector/segmentation.h"
#include "detector/types.h"

namespace fj::core {

struct HandFrame {
  bool valid = false;
  std::optional<Reason> reason;
  cv::Point2f centre;      // centre of mass of the hand without forearm, proc px
  cv::Point2f axis_main;   // unit principal axis, pointing from the wrist towards the fingers
  cv::Point2f axis_minor;  // axis_main turned by +90 deg in image coordinates (x right, y down)
  double sd_main = 0.0, sd_minor = 0.0;  // standard deviations along the axes, proc px
  bool wrist_cut = false;                // a forearm was cut off
  cv::Point2f wrist_a, wrist_b;          // ends of the wrist line across the hand, proc px
  bool forearm_at_border = false;        // the object enters from the image edge
  bool hand_touches_border = false;      // the hand itself (not the forearm) leaves the image
  cv::Point2f palm_centre;               // centre of the largest circle inside the hand, proc px
  double palm_radius = 0.0;              // its radius, proc px
  cv::Mat hand_mask;                     // CV_8U 0/255, the segmented object without the forearm
  std::vector<unsigned char> excluded;   // per contour point: 1 on the image edge or forearm side
};

// `seg` must have found an object. Throws nothing; an undecidable hand gives valid=false with a
// reason.
HandFrame estimateHandFrame(const SegmentationResult& seg, const HandFrameOptions& options);

// PCA of a binary mask: centre of mass and the principal axes (unit, main first). Returns false
// for an empty mask.
bool principalAxes(const cv::Mat& mask, cv::Point2f& centre, cv::Point2f& main, cv::Point2f& minor,
                   double& sd_main, double& sd_minor);

}  // namespace fj::core
