// The band of one long finger: its two boundaries followed level by level from the tip towards the
// palm, in the grey image and the hand mask. A boundary is the hand's outline where the finger is
// free, or the crease (a thin dark line) where it touches its neighbour; both are traced by dynamic
// programming over the levels so that they stay continuous and nearly straight. The band gives the
// finger's centre line (its axis), its width at every level and its distal end on the centre line.
//
// Frames: all positions are processing px (x right, y down). Along the finger, s is the distance
// from the tip along `dir` (px, positive towards the palm); across it, t is the offset along
// perp(dir) (px; the "left" boundary has t < 0, the "right" one t > 0).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

namespace fj::core {

struct FingerBand {
  bool valid = false;
  cv::Point2f tip;                 // the finger's distal end on its centre line, proc px
  cv::Point2f dir;                 // unit axis direction, from the tip towards the palm
  float step = 1.f;                // px between levels
  std::vector<float> s;            // level: distance from `tip` along `dir`, px
  std::vector<float> left, right;  // boundary offsets across the axis at each level, px
  std::vector<unsigned char> left_free, right_free;  // 1 where that boundary is the outline
  float score = 0.f;  // boundary evidence per level of the last trace (crease grey levels)

  // Width (right - left) and centre offset ((left + right) / 2) interpolated at level `at`; 0 when
  // `at` lies outside the traced levels.
  float widthAt(float at) const;
  float centreOffsetAt(float at) const;
  // Median width over the levels in [from, to]; 0 when none.
  float medianWidth(float from, float to) const;
  cv::Point2f pointAt(float at) const { return tip + at * dir; }
};

struct FingerBandOptions {
  float from_fw = 0.9f;    // first level, finger widths from the tip (distal of it lies the nail)
  float to_fw = 4.0f;      // last level, finger widths (beyond the PIP)
  float fit_to_fw = 3.0f;  // the axis is fitted over [from_fw, min(fit_to_fw, length)]
  int iterations = 2;      // axis refits (each resamples the band along the corrected axis)
  float max_turn_deg = 20.f;  // the axis stays within this angle of the initial direction
};

// Traces the band of a finger whose tip is near `tip0` and which runs roughly along `dir0` (unit,
// towards the palm). `grey` is CV_32F (smoothed grey levels), `mask` CV_8U (hand = non-zero), `fw`
// the expected finger width (px), `length` the distance from the tip to the level of the finger's
// gaps (px; the band is not fitted beyond it). Invalid when the axis cannot be found (the centre
// leaves the hand at most levels).
FingerBand traceFingerBand(const cv::Mat& grey, const cv::Mat& mask, cv::Point2f tip0,
                           cv::Point2f dir0, float fw, float length,
                           const FingerBandOptions& options = {});

// The same from several initial directions: each is traced once, the one whose boundaries show the
// strongest evidence is refined. For fingers whose direction is uncertain (touching neighbours).
FingerBand traceFingerBandFrom(const cv::Mat& grey, const cv::Mat& mask, cv::Point2f tip0,
                               const std::vector<cv::Point2f>& directions, float fw, float length,
                               const FingerBandOptions& options = {});

// The distal end of a finger on its axis (the line through `point` along `dir`, unit, towards the
// palm): the most distal crossing of that line with the outline among the contour points within
// `window` of index `near_index`. Without a crossing, the outline point nearest to the line if it
// is within `half_width` px of it, else `point`. Always a point of the outline or `point`.
cv::Point2f distalEndOnAxis(const std::vector<cv::Point2f>& contour, int near_index, int window,
                            cv::Point2f point, cv::Point2f dir, float half_width);

// The web between two neighbouring long fingers: from `start` (the deepest point of the notch in
// the outline) along `dir` (unit, towards the palm) the darkest line is traced by dynamic
// programming through a corridor of +-0.35 `fw`; where the fingers touch it is the crease between
// them, where they part the shadowed table between them. The web is the last point where that line
// is clearly darker than the skin beside it (its grey level below `max_ratio` of the mean at
// +-0.35 `fw` across), followed for at most `max_len` px. Returns the path from `start` to the web
// (at least `start`).
std::vector<cv::Point2f> traceWeb(const cv::Mat& grey, cv::Point2f start, cv::Point2f dir, float fw,
                                  float max_len, float max_ratio = 0.88f);

}  // namespace fj::core
