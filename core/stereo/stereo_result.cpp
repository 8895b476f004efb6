#include "stereo/stereo_result.h"

#include <limits>

namespace fj::core {

std::string_view toString(StereoStatus s) {
  switch (s) {
    case StereoStatus::Triangulated:
      return "triangulated";
    case StereoStatus::SingleView:
      return "single_view";
    case StereoStatus::Mismatch:
      return "mismatch";
    case StereoStatus::Rejected:
      return "rejected";
    case StereoStatus::NoHand:
      return "no_hand";
    case StereoStatus::Error:
      return "error";
  }
  return "error";
}

std::string_view toString(JointIssue i) {
  switch (i) {
    case JointIssue::NotInLeft:
      return "not_in_left";
    case JointIssue::NotInRight:
      return "not_in_right";
    case JointIssue::BehindCamera:
      return "behind_camera";
    case JointIssue::Degenerate:
      return "degenerate";
    case JointIssue::ReprojectionLeft:
      return "reprojection_left";
    case JointIssue::ReprojectionRight:
      return "reprojection_right";
    case JointIssue::Epipolar:
      return "epipolar";
    case JointIssue::HeightImplausible:
      return "height_implausible";
  }
  return "degenerate";
}

const std::array<JointId, kStereoJointCount>& stereoJointIds() {
  static const std::array<JointId, kStereoJointCount> ids = [] {
    std::array<JointId, kStereoJointCount> a{};
    int n = 0;
    for (Finger f : kAllFingers)
      for (JointKind k : {JointKind::Tip, JointKind::Dip, JointKind::Pip, JointKind::Mcp}) {
        if (f == Finger::Thumb && k == JointKind::Dip) continue;
        a[static_cast<std::size_t>(n++)] = {f, k};
      }
    return a;
  }();
  return ids;
}

std::string jointName(Finger finger, JointKind kind) {
  std::string name(toString(finger));
  switch (kind) {
    case JointKind::Tip:
      return name + "_tip";
    case JointKind::Dip:
      return name + (finger == Finger::Thumb ? "_cmc" : "_dip");
    case JointKind::Pip:
      return name + (finger == Finger::Thumb ? "_ip" : "_pip");
    case JointKind::Mcp:
      return name + "_mcp";
  }
  return name;
}

const StereoJoint* StereoResult::joint(Finger finger, JointKind kind) const {
  for (const StereoJoint& j : joints)
    if (j.finger == finger && j.kind == kind) return &j;
  return nullptr;
}

const ScanTarget* StereoResult::target(Finger finger, JointKind kind) const {
  for (const ScanTarget& t : targets)
    if (t.finger == finger && t.kind == kind) return &t;
  return nullptr;
}

int StereoResult::usableJointCount() const {
  int n = 0;
  for (const StereoJoint& j : joints) n += j.usable ? 1 : 0;
  return n;
}

int StereoResult::usableTargetCount() const {
  int n = 0;
  for (const ScanTarget& t : targets) n += t.usable ? 1 : 0;
  return n;
}

const DetectionResult& StereoResult::guidanceResult() const {
  if (left.status != Status::Detected && right.status == Status::Detected) return right;
  return left;
}

JointSet StereoResult::jointSet() const {
  JointSet js;
  js.three_d = true;
  if (status != StereoStatus::Triangulated || usableJointCount() == 0) return js;
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (const StereoJoint& j : joints)
    js.points.push_back(j.usable ? cv::Point3f(static_cast<float>(j.table_mm.x()),
                                               static_cast<float>(j.table_mm.y()),
                                               static_cast<float>(j.table_mm.z()))
                                 : cv::Point3f(kNaN, kNaN, kNaN));
  return js;
}

}  // namespace fj::core
