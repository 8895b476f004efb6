#include "labelling/label_edits.h"

#include <algorithm>
#include <cmath>

namespace fj::ui::labelling {
namespace {

double round2(double v) {
  return std::round(v * 100.0) / 100.0;
}

cv::Point2d rounded(cv::Point2d p) {
  return {round2(p.x), round2(p.y)};
}

bool decided(const core::ImageLabels& l, int k) {
  return l.keypoints[k].labelled() || l.absent[k];
}

void markAnnotated(ImageState& s) {
  s.labels.has_annotation =
      s.labels.has_annotation || s.labels.labelledCount() > 0 || s.labels.absentCount() > 0;
}

int indexIn(const std::vector<int>& order, int k) {
  const auto it = std::find(order.begin(), order.end(), k);
  return it == order.end() ? -1 : static_cast<int>(it - order.begin());
}

}  // namespace

int suggestionCount(const Suggestions& s) {
  return static_cast<int>(
      std::count_if(s.begin(), s.end(), [](const auto& o) { return o.has_value(); }));
}

int decidedCount(const core::ImageLabels& labels, PointSet set) {
  int n = 0;
  for (int k : guidedOrder(set))
    if (decided(labels, k)) ++n;
  return n;
}

ImageStatus statusOf(const core::ImageLabels& labels, PointSet set) {
  const int n = decidedCount(labels, set);
  if (n == pointSetSize(set)) return ImageStatus::Done;
  if (n == 0 && labels.labelledCount() == 0) return ImageStatus::NotStarted;
  return ImageStatus::Partial;
}

int nextUndecided(const core::ImageLabels& labels, PointSet set, int after) {
  const auto& order = guidedOrder(set);
  const int n = static_cast<int>(order.size());
  const int start = indexIn(order, after) + 1;  // -1 + 1: from the start
  for (int i = 0; i < n; ++i) {
    const int k = order[(start + i) % n];
    if (!decided(labels, k)) return k;
  }
  return -1;
}

int nextSuggested(const ImageState& s, PointSet set, int after) {
  const auto& order = guidedOrder(set);
  const int n = static_cast<int>(order.size());
  const int start = indexIn(order, after) + 1;
  for (int i = 0; i < n; ++i) {
    const int k = order[(start + i) % n];
    if (s.suggestions[k] && !decided(s.labels, k)) return k;
  }
  return -1;
}

void placePoint(ImageState& s, int k, cv::Point2d pos, int visibility) {
  s.labels.keypoints[k].pos = rounded(pos);
  s.labels.keypoints[k].visibility = visibility == 1 ? 1 : 2;
  s.labels.absent[k] = false;
  s.suggestions[k].reset();
  markAnnotated(s);
}

void movePoint(ImageState& s, int k, cv::Point2d pos) {
  s.labels.keypoints[k].pos = rounded(pos);
  if (!s.labels.keypoints[k].labelled()) s.labels.keypoints[k].visibility = 2;
  s.labels.absent[k] = false;
  markAnnotated(s);
}

bool acceptSuggestion(ImageState& s, int k, std::optional<cv::Point2d> at) {
  if (!s.suggestions[k] && !at) return false;
  placePoint(s, k, at ? *at : s.suggestions[k]->pos, 2);
  return true;
}

int acceptAllSuggestions(ImageState& s) {
  int n = 0;
  for (int k = 0; k < core::kHandKeypointCount; ++k) {
    if (!s.suggestions[k]) continue;
    if (!decided(s.labels, k)) {
      placePoint(s, k, s.suggestions[k]->pos, 2);
      ++n;
    }
    s.suggestions[k].reset();
  }
  return n;
}

void deletePoint(ImageState& s, int k) {
  s.labels.keypoints[k] = {};
  s.labels.absent[k] = false;
}

void toggleAbsent(ImageState& s, int k) {
  const bool was = s.labels.absent[k];
  s.labels.keypoints[k] = {};
  s.labels.absent[k] = !was;
  s.suggestions[k].reset();
  markAnnotated(s);
}

void moveHand(ImageState& s, cv::Point2d delta, cv::Size size) {
  for (auto& p : s.labels.keypoints) {
    if (!p.labelled()) continue;
    p.pos = rounded({std::clamp(p.pos.x + delta.x, -0.5, size.width - 0.5),
                     std::clamp(p.pos.y + delta.y, -0.5, size.height - 0.5)});
  }
}

double setFingerWidth(ImageState& s, cv::Point2d a, cv::Point2d b) {
  const double w = round2(cv::norm(b - a));
  s.labels.finger_width_px = w;
  s.labels.finger_width_line = std::array<cv::Point2d, 2>{rounded(a), rounded(b)};
  // Files made by the project's scripts repeat the width in the annotation: keep them in step.
  if (s.labels.extra_annotation.contains("finger_width_px"))
    s.labels.extra_annotation["finger_width_px"] = w;
  return w;
}

Suggestions suggestionsFromDetection(const core::DetectionResult& r,
                                     const core::ImageLabels& labels, PointSet set) {
  Suggestions out{};
  if (!r.hasJoints()) return out;
  const core::ImageLabels det = core::labelsFromDetection(r, labels);
  for (int k : guidedOrder(set)) {
    if (!det.keypoints[k].labelled() || decided(labels, k)) continue;
    float confidence = 1.f;
    core::JointKind kind{};
    if (jointKindOf(k, &kind)) confidence = r.fingers[fingerOf(k)].joint(kind).confidence;
    out[k] = Suggestion{det.keypoints[k].pos, confidence};
  }
  return out;
}

core::ImageLabels comparable(core::ImageLabels other, const core::ImageLabels& here, PointSet set) {
  for (int k = 0; k < core::kHandKeypointCount; ++k)
    if (!inPointSet(set, k) && !here.keypoints[k].labelled()) other.keypoints[k].visibility = 0;
  return other;
}

}  // namespace fj::ui::labelling
