// The 3D scene of the stereo setup, in table coordinates (mm, z up, table plane z = 0): the part
// of the table the left camera sees, both camera frustums down to the table, the robot base frame
// axes, and for one stereo result the joints (labelled spheres coloured by stability: stable,
// still settling, not usable), the
// finger polylines tip-DIP-PIP-MCP through the usable joints, and the 58 x 13 mm probe footprint of
// each usable scan target as a thin box on the skin. VTK only (no Qt, no window): the widget
// (view3d_widget.h) renders it.
#pragma once

#include <vtkSmartPointer.h>

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "geometry/stereo_calibration.h"
#include "stereo/scan_target.h"
#include "stereo/stereo_result.h"

class vtkActor;
class vtkBillboardTextActor3D;
class vtkRenderer;

namespace fj::ui {

// Colours, RGB in [0, 1]. Joint spheres are lit so that their middle, facing the camera's light,
// shows the colour itself; their three states use the Okabe-Ito bluish green, yellow and
// vermillion (ui/palette.h), distinguishable with the common colour-vision deficiencies.
struct Scene3dColours {
  static constexpr std::array<double, 3> kBackground{0.12, 0.13, 0.16};
  static constexpr std::array<double, 3> kTable{0.55, 0.55, 0.52};
  static constexpr std::array<double, 3> kFrustumLeft{0.35, 0.65, 1.0};
  static constexpr std::array<double, 3> kFrustumRight{1.0, 0.65, 0.3};
  static constexpr std::array<double, 3> kStableJoint{0.0, 0.62, 0.45};
  static constexpr std::array<double, 3> kSettlingJoint{0.94, 0.89, 0.26};
  static constexpr std::array<double, 3> kUnusableJoint{0.84, 0.37, 0.0};
  static constexpr std::array<double, 3> kFinger{0.95, 0.9, 0.75};
  static constexpr std::array<double, 3> kFootprint{0.2, 0.35, 1.0};
  static constexpr std::array<std::array<double, 3>, 3> kRobotAxes{
      {{1.0, 0.2, 0.2}, {0.2, 1.0, 0.2}, {0.3, 0.4, 1.0}}};  // the robot base's x, y, z
};

class Scene3d {
 public:
  enum class View { Top, Side, Camera };
  // How a drawn (triangulated) joint is coloured: usable and held still long enough (the
  // stability monitor's JointStability::Stable); usable but still settling (the hand is not yet
  // stable, or this joint has too few frames in the hold, or no stability is known); not usable.
  enum class JointState { Stable, Settling, Unusable };
  static const std::array<double, 3>& colour(JointState state);
  static constexpr double kJointRadiusMm = 4.0;
  static constexpr double kFootprintThicknessMm = 2.0;  // the box rises this far above the skin
  // Light enough that the joint spheres under the footprints keep their colours.
  static constexpr double kFootprintOpacity = 0.2;
  static constexpr double kRobotAxisMm = 80.0;  // length of the robot base frame's axes

  Scene3d();
  ~Scene3d();
  Scene3d(const Scene3d&) = delete;
  Scene3d& operator=(const Scene3d&) = delete;

  vtkRenderer* renderer() const;

  // The static setup: table area, frustums and robot axes. Replaces the previous setup.
  void setCalibration(const core::StereoCalibration& calibration);
  bool hasCalibration() const { return calibration_.has_value(); }
  // One result's joints, finger lines and probe footprints (replaces the previous result).
  // `stability`: the stability monitor's per-joint states of this frame, stereoJointIds() order
  // (StabilityUpdate::joints); empty when unknown (usable joints then count as settling).
  void setResult(const core::StereoResult& result,
                 const std::vector<core::JointStability>& stability = {},
                 const core::TargetOptions& options = core::TargetOptions{});
  void clearResult();

  // Places the camera: straight down onto the table area; from its -y side at 30 degrees above the
  // table (onto the hand, closer, when one is shown); or at the left camera looking as it does.
  // Without a calibration, onto the result.
  void setView(View view);

  // What is on show (for tests and the status line).
  int stableJointCount() const { return stable_joints_; }
  int settlingJointCount() const { return settling_joints_; }
  int usableJointCount() const { return stable_joints_ + settling_joints_; }
  int unusableJointCount() const { return unusable_joints_; }
  // The state each joint of the result is drawn in, stereoJointIds() order; nothing for joints
  // that are not triangulated (not drawn).
  const std::vector<std::optional<JointState>>& jointStates() const { return joint_states_; }
  int footprintCount() const { return footprints_; }
  // The corners of the table area, table mm (empty without a calibration).
  const std::vector<Eigen::Vector3d>& tableArea() const { return table_area_; }

 private:
  void removeResultActors();

  vtkSmartPointer<vtkRenderer> renderer_;
  std::optional<core::StereoCalibration> calibration_;
  std::vector<vtkSmartPointer<vtkActor>> setup_actors_, result_actors_;
  std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels_;
  std::vector<Eigen::Vector3d> table_area_;
  Eigen::Vector3d result_centre_ = Eigen::Vector3d::Zero();
  std::vector<std::optional<JointState>> joint_states_;
  int stable_joints_ = 0, settling_joints_ = 0, unusable_joints_ = 0, footprints_ = 0;
};

}  // namespace fj::ui
