// Hand-like silhouettes drawn with OpenCV primitives, with their truth: the fixtures of the
// evaluation tests and the fallback frames of the benchmark when no real photos are present.
// Not a synthetic-data generator (that is core/synth): a flat-coloured palm ellipse, five
// round-capped finger bars and a forearm entering from the top edge, on a dark table with noise.
#pragma once

#include <opencv2/core.hpp>

#include "io/coco.h"

namespace fj::test {

struct HandPose {
  cv::Size size{400, 300};      // frame size; the hand scales with the width
  double angle_deg = 0.0;       // rotation about the frame centre (positive: clockwise on screen)
  cv::Point2d shift{0.0, 0.0};  // px of the 400-wide canonical frame, before scaling
  bool mirror = false;          // the other hand
  unsigned seed = 1;            // sensor noise
  double noise_sigma = 2.0;     // grey levels, on frame and background independently
};

struct DrawnHand {
  cv::Mat image;             // BGR8
  cv::Mat background;        // the same table without the hand, BGR8
  core::ImageLabels labels;  // file_name empty; truth of MCP, PIP/IP, DIP, tips (visibility 2)
                             // and the four gaps (visibility 2); finger_width_px and hand set
};

DrawnHand drawHand(const HandPose& pose = {});

}  // namespace fj::test
