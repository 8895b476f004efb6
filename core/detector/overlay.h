// Drawing a detection onto its frame (the CLI's --overlay images and the evaluation's worst cases).
// The GUI draws the same layers itself with QPainter.
#pragma once

#include <opencv2/core.hpp>

#include "detector/detection_result.h"

namespace fj::core {

struct OverlayLayers {
  bool hand_area = true;
  bool centre_axes = true;
  bool tips = true;
  bool gaps = true;
  bool finger_vectors = true;
  bool joints = true;
  bool labels = true;
  bool reasons = true;
};

// Returns a BGR8 copy of `frame` (any format toBgr8 accepts) with the layers drawn. Line widths and
// font sizes scale with the image so the overlay stays legible from 300 px to 4000 px.
cv::Mat drawOverlay(const cv::Mat& frame, const DetectionResult& result,
                    const OverlayLayers& layers = {});

// Colours (BGR) used for each finger, shared with the GUI's palette: distinguishable for the common
// colour-vision deficiencies (Okabe & Ito's palette).
cv::Scalar fingerColour(Finger f);

}  // namespace fj::core
