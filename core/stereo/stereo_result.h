// The result of one stereo frame pair: both 2D detections, the triangulated joints and the scan
// targets for the robot.
//
// Frames and units: table frame (mm, z up, table plane z = 0), left camera frame (mm, OpenCV
// convention: x right, y down, z forwards; the raw, unrectified left camera), robot base frame
// (mm, calibration.table_to_robot). Image px with the origin at the centre of the top-left pixel.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "detector/detection_result.h"
#include "detector/types.h"
#include "stability/stability_monitor.h"

namespace fj::core {

enum class StereoStatus {
  Triangulated,  // both images accepted a detection of the same hand; joints were triangulated
  SingleView,    // only one image accepted a detection: nothing triangulated (counts as movement)
  Mismatch,      // both accepted one, but they disagree (left and right hand): nothing triangulated
  Rejected,      // a hand, but neither image accepted its detection (see the results' reasons)
  NoHand,        // no hand in either image
  Error          // an image could not be processed (see the results' error messages)
};
std::string_view toString(StereoStatus s);

// Why a joint is not usable (snake_case names in JSON).
enum class JointIssue {
  NotInLeft,          // not located in the left image
  NotInRight,         // not located in the right image
  BehindCamera,       // the triangulated point lies behind a camera
  Degenerate,         // the rays are nearly parallel (too little parallax)
  ReprojectionLeft,   // reprojection error in the left image above the threshold
  ReprojectionRight,  // the same in the right image
  Epipolar,           // the two detections disagree with the epipolar constraint
  HeightImplausible   // implausibly far below or above the table plane or its finger's joints
};
std::string_view toString(JointIssue i);

// The joints of the stereo result, in this fixed order: for each finger thumb..little its tip, DIP,
// PIP and MCP; the thumb has no DIP (its PIP is the interphalangeal joint, named thumb_ip).
inline constexpr int kStereoJointCount = 19;
struct JointId {
  Finger finger;
  JointKind kind;
};
const std::array<JointId, kStereoJointCount>& stereoJointIds();
// "index_pip", "thumb_ip", "little_tip": the names of the 21-point hand layout (labels,
// truth.json).
std::string jointName(Finger finger, JointKind kind);

struct StereoJoint {
  Finger finger = Finger::Thumb;
  JointKind kind = JointKind::Tip;
  std::string name() const { return jointName(finger, kind); }

  bool valid_left = false, valid_right = false;  // located in each image
  // The detections, px of the images the detector saw (rectified when StereoOptions::rectify) ...
  Eigen::Vector2d left_px = Eigen::Vector2d::Zero(), right_px = Eigen::Vector2d::Zero();
  // ... the same in px of the raw camera images ...
  Eigen::Vector2d left_raw_px = Eigen::Vector2d::Zero(), right_raw_px = Eigen::Vector2d::Zero();
  // ... and the correspondence that was triangulated (px of the detection images): the detections
  // moved onto the finger's measured centre lines and onto a common epipolar line when `refined`,
  // else the detections themselves.
  bool refined = false;
  Eigen::Vector2d left_refined_px = Eigen::Vector2d::Zero();
  Eigen::Vector2d right_refined_px = Eigen::Vector2d::Zero();

  bool triangulated = false;  // located in both images and the triangulation succeeded
  bool usable = false;        // triangulated and every error within its threshold
  std::vector<JointIssue> issues;

  Eigen::Vector3d table_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_mm = Eigen::Vector3d::Zero();  // left camera frame
  Eigen::Vector3d robot_mm = Eigen::Vector3d::Zero();
  // Distance between the triangulated point's image and the detection (left_px, right_px), px.
  double reprojection_left_px = 0.0, reprojection_right_px = 0.0;
  double epipolar_px = 0.0;   // the detections' disagreement with the epipolar constraint, px
  double parallax_deg = 0.0;  // angle between the two rays
};

// Where and how the probe is laid on one joint. Probe frame: origin at the middle of the probe face
// where it touches the skin; x along the probe's long (58 mm) side towards the fingertip, y along
// its short (13 mm) side, z along the ultrasound beam, into the finger (= -normal).
struct ScanTarget {
  Finger finger = Finger::Index;
  JointKind kind = JointKind::Pip;  // Mcp, Pip, Dip (thumb: Mcp, and Pip = the IP joint)
  std::string name() const { return jointName(finger, kind); }
  bool usable = false;  // the joint is usable and the finger's direction is known

  Eigen::Vector3d joint_table_mm = Eigen::Vector3d::Zero();    // the triangulated joint
  Eigen::Vector3d contact_table_mm = Eigen::Vector3d::Zero();  // skin above it (probe origin)
  Eigen::Vector3d direction_table = Eigen::Vector3d::UnitX();  // finger direction in the table
                                                               // plane (z = 0), unit, to the tip
  Eigen::Vector3d axis_table = Eigen::Vector3d::UnitX();       // the finger's 3D axis, unit
  Eigen::Vector3d normal_table = Eigen::Vector3d::UnitZ();     // dorsal surface normal, unit
  double finger_radius_mm = 0.0;
  Eigen::Matrix4d probe_to_table = Eigen::Matrix4d::Identity();
  Eigen::Matrix4d probe_to_robot = Eigen::Matrix4d::Identity();
};

struct StereoResult {
  StereoStatus status = StereoStatus::NoHand;
  // The 2D detections, in the px of the images they ran on (rectified when `rectified`).
  DetectionResult left, right;
  bool rectified = false;
  cv::Mat left_image, right_image;  // those images (BGR8; shared with the caller's buffers)
  Handedness hand = Handedness::Unknown;

  std::vector<StereoJoint> joints;  // kStereoJointCount entries in stereoJointIds() order
  std::vector<ScanTarget> targets;  // computeTargets(): DIP, PIP, MCP per finger (thumb IP, MCP)
  double total_ms = 0.0;            // wall time of StereoDetector::detect

  const StereoJoint* joint(Finger finger, JointKind kind) const;
  const ScanTarget* target(Finger finger, JointKind kind) const;
  int usableJointCount() const;
  int usableTargetCount() const;

  // For StabilityMonitor::update(guidanceResult(), t, &jointSet()): the detection that stands for
  // the pair (the left one, or the right one when only that was accepted) ...
  const DetectionResult& guidanceResult() const;
  // ... and the joints' table positions (mm, three_d), one slot per joint in stereoJointIds()
  // order, NaN for joints that are not usable (the monitor compares the joints two frames share).
  // Empty unless status is Triangulated with a usable joint: a detection valid in only one image
  // counts as movement.
  JointSet jointSet() const;
};

}  // namespace fj::core
