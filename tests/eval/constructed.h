// Constructed labels and detections with known errors, shared by the evaluation tests.
#pragma once

#include <string>

#include "eval/evaluation.h"

namespace fj::core {

// A hand with fingers pointing down (+y): finger f has its tip at (100 + 40 f, 200), PIP at y 150
// and MCP at y 100; gaps between the MCPs at y 90. Finger width 20 px.
inline ImageLabels truthLabels(const std::string& file) {
  ImageLabels lab;
  lab.file_name = file;
  lab.width = 400;
  lab.height = 300;
  lab.finger_width_px = 20.0;
  for (Finger f : kAllFingers) {
    const double x = 100 + 40 * idx(f);
    lab.keypoints[keypointIndex(f, JointKind::Tip)] = {{x, 200}, 2};
    lab.keypoints[keypointIndex(f, JointKind::Pip)] = {{x, 150}, 2};
    lab.keypoints[keypointIndex(f, JointKind::Mcp)] = {{x, 100}, 1};  // estimated: still scored
  }
  lab.gaps[0] = {{120, 90}, 2};
  lab.gaps[1] = {{160, 90}, 1};  // touching fingers: not scored
  return lab;
}

// A detection equal to the truth, optionally shifted.
inline DetectionResult detection(cv::Point2f shift = {0, 0}) {
  DetectionResult r;
  r.status = Status::Detected;
  r.image_size = {400, 300};
  r.hand = Handedness::Right;
  r.finger_width_px = 18.f;
  r.axis_main = {0, 1};
  for (Finger f : kAllFingers) {
    FingerResult& fr = r.fingers[idx(f)];
    const float x = 100.f + 40.f * static_cast<float>(idx(f));
    fr.tip = {cv::Point2f(x, 200) + shift, 1.f, true};
    fr.pip = {cv::Point2f(x, 150) + shift, 1.f, true};
    fr.mcp = {cv::Point2f(x, 100) + shift, 1.f, true};
    fr.direction = {0, 1};
  }
  for (int g = 0; g < kGapCount; ++g)
    r.gaps[g] = {cv::Point2f(120.f + 40.f * static_cast<float>(g), 90) + shift, 1.f, true};
  r.timing.total_ms = 10.0;
  r.timing.preprocessing_ms = 6.0;
  return r;
}

inline ImageEval scored(const std::string& file, const DetectionResult& r,
                        const ImageLabels* labels) {
  ImageEval im;
  im.file = file;
  im.in_labels = labels != nullptr;
  im.result = r;
  im.has_joints = r.hasJoints();
  im.accepted = isAccepted(r);
  scoreImage(im, labels);
  return im;
}

}  // namespace fj::core
