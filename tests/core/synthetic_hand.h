// Hands of known geometry drawn for the detector's stage tests: palm, four long fingers as
// capsules, a thumb, an optional forearm entering from the top edge, knuckle creases, on a light or
// a dark table (with its empty-table frame). Proportions follow the medians of the person-made
// labels (tip-to-PIP and tip-to-MCP distances in finger widths). All positions are image px (x
// right, y down); at angle 0 the fingers point down (+y) and the forearm enters from the top.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "detector/types.h"

namespace fj::test {

struct SyntheticHandOptions {
  cv::Size size{400, 300};
  bool dark_table = false;     // dark table (hand brighter) instead of a light one (hand darker)
  bool right_hand = true;      // dorsal view: a right hand pointing down has its thumb at +x
  bool fingers_touch = false;  // long fingers side by side and parallel, creases between them
  bool creases = true;         // dark skin creases across the PIP and DIP knuckles
  bool forearm = true;         // forearm from the top edge, narrower than the palm
  double angle_deg = 0.0;      // rotation of the whole hand about the image centre
  double finger_width = 28.0;  // FW, px
  double noise_sigma = 1.5;    // Gaussian sensor noise, grey levels
  cv::Point2f centre{200.f, 105.f};  // the middle finger's MCP at angle 0
  double crease_offset_fw = 0.0;     // the middle finger's PIP (creases and truth) moved towards
                                     // the palm by this many FW from its proportionate place
  bool little_finger = true;         // false: drawn without its little finger
  bool thumb_adducted = false;       // thumb parallel to the index and touching it along its
                                     // length (a crease between them), its tip short of the index's
};

struct SyntheticHand {
  cv::Mat image;       // BGR8
  cv::Mat background;  // the empty table, BGR8, with its own noise
  cv::Mat mask;        // CV_8U, 255 where hand or forearm was drawn
  std::array<cv::Point2f, core::kFingerCount> tip, pip, mcp;  // thumb: pip is its IP
  std::array<cv::Point2f, core::kGapCount> gap;               // webs: thumb-index .. ring-little
  cv::Point2f wrist;                                          // middle of the wrist line
  double fw = 0.0;
  core::Handedness hand = core::Handedness::Right;
};

SyntheticHand drawSyntheticHand(const SyntheticHandOptions& options = {});

// A filled capsule (a thick segment with round ends) from a to b of the given width.
void drawCapsule(cv::Mat& img, cv::Point2f a, cv::Point2f b, double width, const cv::Scalar& c);

}  // namespace fj::test
