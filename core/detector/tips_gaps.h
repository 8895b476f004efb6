// Stage 3: fingertips from the hand contour and its convex hull, the gaps between neighbouring
// fingers by a search along the hand edge, the thumb and so the handedness.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "detector/detector_options.h"
#include "detector/hand_frame.h"
#include "detector/segmentation.h"
#include "detector/types.h"

namespace fj::core {

struct TipsGaps {
  bool valid = false;
  std::optional<Reason> reason;
  std::vector<cv::Point2f> contour;     // smoothed contour, proc px, starting on the forearm side
  std::vector<unsigned char> excluded;  // per point of `contour`: image edge or forearm
  std::vector<cv::Point2f> candidates;  // every fingertip candidate found, proc px
  std::vector<float> candidate_turn;    // the outline's turn around each candidate's cap, rad
  std::array<int, kFingerCount> tip_at{};  // index into `contour`, thumb..little
  std::array<cv::Point2f, kFingerCount> tips;
  std::array<float, kFingerCount> tip_confidence{};
  std::array<int, kGapCount> gap_at{};      // index into `contour` of the edge point of each gap
  std::array<cv::Point2f, kGapCount> gaps;  // thumb-index, index-middle, middle-ring, ring-little
  std::array<float, kGapCount> gap_confidence{};
  std::array<bool, kGapCount> gap_extended{};  // fingers touch: the gap was traced along the valley
  std::array<std::vector<cv::Point2f>, kGapCount>
      split;                  // traced valley, from the notch to the gap
  double finger_width = 0.0;  // first estimate of the finger width, proc px
  double cap_width =
      0.0;  // finger width guessed from the fingertip caps (guides the choice), proc px
  double thumb_confidence = 0.0;  // how clearly one end tip is the thumb, [0, 1]
  Handedness hand = Handedness::Unknown;
  bool contour_reversed = false;  // thumb..little runs against the contour's index direction
};

// Typical finger width over the radius of the palm's inscribed circle: the scale of the fingertip
// search before any finger is measured. The median over the person-made 11k labels in
// ../shared/data (0.47; 5% and 95% quantiles 0.41 and 0.59).
inline constexpr double kFingerWidthPerPalmRadius = 0.47;

// A fingertip candidate for selectFiveTips (proc px; contour indices of the unrolled contour).
struct TipCandidate {
  cv::Point2f pos;
  double turn = 0.0;        // cap turning, rad
  int first = 0, last = 0;  // contour span of its cap(s); first < last for a merged pair
  double cost = 0.0;        // prior cost of the candidate (merged pairs), half turns
};

// Nearest a long fingertip lies to the palm centre, in palm radii.
inline constexpr double kMinLongTipRho = 1.35;

// Chooses the five tips among candidates sorted by contour span (see tips_gaps.cpp). Returns the
// indices of the chosen candidates in contour order, or all -1 when no five of them fit a hand
// (fewer than five non-overlapping candidates, fewer than four far enough out for long fingers, or,
// with `require_gaps`, no choice with a gap between every two neighbours: an outline point between
// their caps on the palm's side of the line joining them). `thumb_end`: 0 the thumb is the first
// chosen (in contour order), 1 the last, -1 either; `cost` receives the choice's cost (half turns)
// when not null.
std::array<int, 5> selectFiveTips(const std::vector<cv::Point2f>& contour,
                                  const std::vector<TipCandidate>& candidates, cv::Point2f palm,
                                  double palm_radius, double finger_width, int thumb_end = -1,
                                  double* cost = nullptr, bool require_gaps = true);

// Depth of a concavity of the contour between indices ka < kb (below their chord) and its width
// at half that depth, proc px.
struct BayShape {
  float depth = 0.f;
  float width_at_half = 0.f;
};
BayShape bayShape(const std::vector<cv::Point2f>& contour, int ka, int kb);

// Deepest bay a lost nail leaves between its two horns, in finger widths: a nail is shorter than a
// finger is wide. The slit between two neighbouring fingertips runs on towards their web.
inline constexpr double kMaxNailBayDepthFw = 1.25;

// Two neighbouring fingertip candidates at contour indices ka < kb read as one fingertip whose
// nail was lost to the table (its two horns, with a bay between them): the prior cost of that
// reading in half turns, low when the bay is wide at half its depth or the horns are very close;
// nullopt when they are no such pair (1.1 finger widths apart or more, or the bay deeper than
// kMaxNailBayDepthFw).
std::optional<double> nailBayPairCost(const std::vector<cv::Point2f>& contour, int ka, int kb,
                                      double finger_width);

// `grey` is the processing-scale frame as smoothed CV_32F grey levels (the valley between touching
// fingers is traced in it).
TipsGaps findTipsAndGaps(const cv::Mat& grey, const SegmentationResult& seg, const HandFrame& frame,
                         const TipsGapsOptions& options, const HandFrameOptions& frame_options);

// Handedness from the thumb's side (dorsal view, palm down unless `palm_faces_camera`):
// in image coordinates (y down), a right hand seen from the back has its thumb on the left when the
// fingers point up, i.e. cross(finger direction, thumb - centre) < 0.
Handedness handednessFromThumb(cv::Point2f centre, cv::Point2f finger_direction,
                               cv::Point2f thumb_tip, bool palm_faces_camera);

}  // namespace fj::core
