// The edits the labelling tool makes to one image, as plain functions on its state: the widget
// decides which edit the user asked for and pushes the result as one undo command. Positions are
// image px (origin at the centre of the top-left pixel), stored rounded to 0.01 px.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>

#include "detector/detection_result.h"
#include "io/coco.h"
#include "io/label_compare.h"
#include "labelling/skeleton_template.h"

namespace fj::ui::labelling {

// A detector's proposal for one point, shown until it is accepted, moved or cleared. In memory
// only: it is never written to the labels file.
struct Suggestion {
  cv::Point2d pos{0.0, 0.0};  // image px
  float confidence = 0.f;
};
using Suggestions = std::array<std::optional<Suggestion>, core::kHandKeypointCount>;
int suggestionCount(const Suggestions& s);

// Everything an edit of one image changes.
struct ImageState {
  core::ImageLabels labels;
  Suggestions suggestions{};
};

enum class ImageStatus { NotStarted, Partial, Done };
// Done when every point of `set` is labelled or marked absent; not started when none is.
ImageStatus statusOf(const core::ImageLabels& labels, PointSet set);
int decidedCount(const core::ImageLabels& labels, PointSet set);

// The next point of the guided order after `after` (-1: from the start) that is neither placed
// nor absent, wrapping round; -1 when every point of the set is decided.
int nextUndecided(const core::ImageLabels& labels, PointSet set, int after);
// The next point after `after` in the guided order that still has a suggestion; -1 when none.
int nextSuggested(const ImageState& s, PointSet set, int after);

// Places (or places again) point k; its suggestion is dropped and it is no longer absent.
void placePoint(ImageState& s, int k, cv::Point2d pos, int visibility);
// Moves a placed point (an unplaced one is placed as visible).
void movePoint(ImageState& s, int k, cv::Point2d pos);
// Makes k's suggestion a visible label, at `at` when given (a dragged suggestion). False when
// there is nothing to accept.
bool acceptSuggestion(ImageState& s, int k, std::optional<cv::Point2d> at = std::nullopt);
// Accepts every suggestion of a point that is neither placed nor absent and drops the others.
// Returns the number of points placed.
int acceptAllSuggestions(ImageState& s);
// Removes point k (placed or absent) so that it can be placed again.
void deletePoint(ImageState& s, int k);
// Marks point k absent, or not absent any more when it was.
void toggleAbsent(ImageState& s, int k);
// Moves every placed point by `delta`, keeping them inside an image of `size`.
void moveHand(ImageState& s, cv::Point2d delta, cv::Size size);
// The finger width from two clicks across the finger; returns it in px.
double setFingerWidth(ImageState& s, cv::Point2d a, cv::Point2d b);

// The detector's joints as suggestions for the points of `set` that are neither placed nor
// absent.
Suggestions suggestionsFromDetection(const core::DetectionResult& r,
                                     const core::ImageLabels& labels, PointSet set);
// Another labelling reduced to what is compared with `here`: the points of `set` and those
// labelled here (the detector always gives DIPs; a second annotator may have used all 21).
core::ImageLabels comparable(core::ImageLabels other, const core::ImageLabels& here, PointSet set);

}  // namespace fj::ui::labelling
