// The one result type that flows from the detector to every consumer (CLI JSON, overlays, GUI
// layers, stability, stereo, evaluation). All positions are image px of the input frame, origin at
// the centre of the top-left pixel, x right, y down.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "detector/types.h"

namespace fj::core {

struct Keypoint {
  cv::Point2f pos{0.f, 0.f};  // image px
  float confidence = 0.f;     // [0, 1]; 0 together with valid=false when not located
  bool valid = false;
};

struct FingerResult {
  Keypoint tip, dip, pip, mcp;           // thumb: pip is the IP joint, dip is not valid
  cv::Point2f base{0.f, 0.f};            // end of the finger vector between its gaps, image px
  cv::Point2f direction{0.f, 0.f};       // unit vector from the base towards the tip
  float length_px = 0.f;                 // tip to base along the finger, image px
  float width_px = 0.f;                  // width across the PIP, image px (0 when not measured)
  std::vector<cv::Point2f> centre_line;  // thumb: its traced centre line, tip first, image px

  const Keypoint& joint(JointKind k) const;
};

// Milliseconds spent per stage (steady clock, the calling thread).
struct StageTimes {
  double preprocessing_ms = 0.0;    // conversion, decimation, table model, segmentation
  double centre_rotation_ms = 0.0;  // PCA, wrist cut, palm
  double tips_gaps_ms = 0.0;
  double joints_ms = 0.0;
  double verification_ms = 0.0;
  double total_ms = 0.0;
};

struct DetectionResult {
  Status status = Status::NoHand;
  std::vector<Reason> reasons;  // why rejected / no hand / error; empty when detected
  std::string error_message;    // human detail for Status::Error (English, for logs and the CLI)
  cv::Size image_size;
  int processing_scale = 1;  // the frame was decimated by this factor for processing

  Handedness hand = Handedness::Unknown;
  std::array<FingerResult, kFingerCount> fingers;
  std::array<Keypoint, kGapCount> gaps;  // thumb-index, index-middle, middle-ring, ring-little
  float finger_width_px = 0.f;           // detector's estimate, middle finger across its PIP

  std::vector<cv::Point> contour;  // hand outline (forearm cut off), image px
  std::vector<cv::Point2f> tip_candidates;
  std::array<std::vector<cv::Point2f>, kGapCount>
      gap_splits;                    // valleys traced between touching fingers
  cv::Point2f centre{0.f, 0.f};      // centre of mass of the hand, image px
  cv::Point2f axis_main{0.f, 0.f};   // unit, wrist -> fingers
  cv::Point2f axis_minor{0.f, 0.f};  // unit, axis_main turned +90 deg
  float sd_main_px = 0.f, sd_minor_px = 0.f;
  cv::Point2f palm_centre{0.f, 0.f};
  float palm_radius_px = 0.f;
  bool wrist_cut = false;
  cv::Point2f wrist_a{0.f, 0.f}, wrist_b{0.f, 0.f};
  bool hand_touches_border = false;
  float hand_area_px = 0.f;
  bool verified = false;  // verification ran (it can be switched off)

  StageTimes timing;

  // True when all five fingers carry joints (status detected, or rejected after the joints stage).
  bool hasJoints() const;
  bool hasReason(Reason r) const;
};

}  // namespace fj::core
