#include "stereo/scan_target.h"

#include <cmath>

#include "detector/errors.h"

namespace fj::core {
namespace {

// Joints of one finger from the tip to the MCP, as present in stereoJointIds().
std::vector<const StereoJoint*> fingerChain(const std::vector<StereoJoint>& joints, Finger f) {
  std::vector<const StereoJoint*> chain;
  for (const StereoJoint& j : joints)
    if (j.finger == f) chain.push_back(&j);
  return chain;  // tip, (dip), pip, mcp
}

}  // namespace

void TargetOptions::check() const {
  if (!(probe_length_mm > 0.0 && probe_length_mm < 500.0))
    throw Error(ErrorCode::InvalidOptions, "targets.probe_length_mm", "must be in (0, 500) mm");
  if (!(probe_width_mm > 0.0 && probe_width_mm < 500.0))
    throw Error(ErrorCode::InvalidOptions, "targets.probe_width_mm", "must be in (0, 500) mm");
  if (!(default_finger_width_mm > 2.0 && default_finger_width_mm < 60.0))
    throw Error(ErrorCode::InvalidOptions, "targets.default_finger_width_mm",
                "must be in (2, 60) mm");
}

double fingerRadiusMm(const DetectionResult& detection, Finger finger, double depth_mm,
                      double focal_px, const TargetOptions& options) {
  double width_px = detection.fingers[idx(finger)].width_px;
  if (!(width_px > 0.0)) width_px = detection.finger_width_px;
  if (width_px > 0.0 && depth_mm > 0.0 && focal_px > 0.0) {
    const double mm = width_px * depth_mm / focal_px;
    if (mm > 2.0 && mm < 60.0) return 0.5 * mm;
  }
  return 0.5 * options.default_finger_width_mm;
}

std::vector<ScanTarget> computeTargets(const std::vector<StereoJoint>& joints,
                                       const std::array<double, kFingerCount>& radii_mm,
                                       const Eigen::Matrix4d& table_to_robot) {
  std::vector<ScanTarget> targets;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (Finger f : kAllFingers) {
    const std::vector<const StereoJoint*> chain = fingerChain(joints, f);
    for (std::size_t k = 1; k < chain.size(); ++k) {  // every joint but the tip
      const StereoJoint& j = *chain[k];
      ScanTarget t;
      t.finger = f;
      t.kind = j.kind;
      t.joint_table_mm = j.table_mm;
      t.finger_radius_mm = radii_mm[idx(f)];
      // Nearest usable distal and proximal neighbours (the joint itself when there is none).
      const StereoJoint* distal = nullptr;
      for (std::size_t d = k; d-- > 0;)
        if (chain[d]->usable) {
          distal = chain[d];
          break;
        }
      const StereoJoint* proximal = nullptr;
      for (std::size_t p = k + 1; p < chain.size(); ++p)
        if (chain[p]->usable) {
          proximal = chain[p];
          break;
        }
      const Eigen::Vector3d from = proximal ? proximal->table_mm : j.table_mm;
      const Eigen::Vector3d to = distal ? distal->table_mm : j.table_mm;
      const bool have_axis = j.usable && (distal || proximal) && (to - from).norm() > 1.0;
      if (have_axis) {
        t.axis_table = (to - from).normalized();
        Eigen::Vector3d flat(t.axis_table.x(), t.axis_table.y(), 0.0);
        if (flat.norm() > 1e-6) t.direction_table = flat.normalized();
        t.normal_table = (up - up.dot(t.axis_table) * t.axis_table).normalized();
        t.usable = t.normal_table.allFinite() && flat.norm() > 0.2;
      }
      if (!t.usable) {
        t.axis_table = t.direction_table;
        t.normal_table = up;
      }
      t.contact_table_mm = t.joint_table_mm + t.finger_radius_mm * t.normal_table;
      const Eigen::Vector3d x =
          (t.axis_table - t.axis_table.dot(t.normal_table) * t.normal_table).normalized();
      const Eigen::Vector3d z = -t.normal_table;
      const Eigen::Vector3d y = z.cross(x);
      t.probe_to_table.setIdentity();
      t.probe_to_table.block<3, 1>(0, 0) = x;
      t.probe_to_table.block<3, 1>(0, 1) = y;
      t.probe_to_table.block<3, 1>(0, 2) = z;
      t.probe_to_table.block<3, 1>(0, 3) = t.contact_table_mm;
      t.probe_to_robot = table_to_robot * t.probe_to_table;
      targets.push_back(t);
    }
  }
  return targets;
}

void setTableToRobot(StereoResult& result, const Eigen::Matrix4d& table_to_robot) {
  for (StereoJoint& j : result.joints) j.robot_mm = transformPoint(table_to_robot, j.table_mm);
  for (ScanTarget& t : result.targets) t.probe_to_robot = table_to_robot * t.probe_to_table;
}

std::array<Eigen::Vector3d, 4> probeFootprint(const ScanTarget& target,
                                              const TargetOptions& options) {
  const Eigen::Vector3d c = target.probe_to_table.block<3, 1>(0, 3);
  const Eigen::Vector3d x =
      target.probe_to_table.block<3, 1>(0, 0) * (0.5 * options.probe_length_mm);
  const Eigen::Vector3d y =
      target.probe_to_table.block<3, 1>(0, 1) * (0.5 * options.probe_width_mm);
  return {c + x + y, c - x + y, c - x - y, c + x - y};
}

}  // namespace fj::core
