// Scan targets: where and how the 58 x 13 mm ultrasound probe is laid on each joint, computed from
// the triangulated joints of one hand.
#pragma once

#include <vector>

#include "geometry/stereo_calibration.h"
#include "stereo/stereo_result.h"

namespace fj::core {

struct TargetOptions {
  double probe_length_mm = 58.0;  // along the finger (probe x)
  double probe_width_mm = 13.0;   // across the finger (probe y)
  // Used when no finger width was measured in the images, mm (across the PIP of a middle finger).
  double default_finger_width_mm = 17.0;
  // Throws Error(InvalidOptions, "<field>", why).
  void check() const;
};

// The finger radius (mm) at a joint from the measured finger width (image px across the PIP of
// that finger, else the detector's hand-wide estimate) at the joint's depth in the detection
// camera; `default_finger_width_mm` / 2 when nothing was measured.
double fingerRadiusMm(const DetectionResult& detection, Finger finger, double depth_mm,
                      double focal_px, const TargetOptions& options);

// The targets of a result with triangulated joints: DIP, PIP and MCP of each long finger, IP and
// MCP of the thumb (14, finger-major thumb..little, distal first). A target is usable when its
// joint is usable and the finger's axis could be measured from usable neighbouring joints of the
// same finger.
//   axis: from the nearest usable proximal joint to the nearest usable distal one (MCP..tip);
//   direction_table: the axis projected onto the table plane, normalised;
//   normal_table: the table's up direction made perpendicular to the axis;
//   contact_table_mm = joint + radius * normal (the skin over the joint; the joint is the centre
//   of the finger there);
//   probe_to_table: origin at the contact point, x = axis, z = -normal, y = z cross x.
// `radii_mm` holds the finger radius per finger (fingerRadiusMm).
std::vector<ScanTarget> computeTargets(const std::vector<StereoJoint>& joints,
                                       const std::array<double, kFingerCount>& radii_mm,
                                       const Eigen::Matrix4d& table_to_robot);

// Re-expresses `result` in another robot base frame (a new hand-eye calibration): every joint's
// robot_mm and every target's probe_to_robot from their table-frame values and `table_to_robot`
// (table mm -> robot base mm). Everything in the table and camera frames stays as it is.
void setTableToRobot(StereoResult& result, const Eigen::Matrix4d& table_to_robot);

// The four corners of the probe footprint of a target on the skin (probe frame x = +-length/2,
// y = +-width/2, z = 0), table mm, in order around the rectangle.
std::array<Eigen::Vector3d, 4> probeFootprint(const ScanTarget& target,
                                              const TargetOptions& options = {});

}  // namespace fj::core
