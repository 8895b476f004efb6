#include "view3d/scene3d.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace fj::ui {
namespace {

using Colour = std::array<double, 3>;

// Line segments (pairs of points) with one colour each.
class Lines {
 public:
  void add(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Colour& colour) {
    const vtkIdType ia = points_->InsertNextPoint(a.data());
    const vtkIdType ib = points_->InsertNextPoint(b.data());
    const vtkIdType ids[2] = {ia, ib};
    cells_->InsertNextCell(2, ids);
    colours_->InsertNextTuple3(255 * colour[0], 255 * colour[1], 255 * colour[2]);
  }
  bool empty() const { return cells_->GetNumberOfCells() == 0; }
  vtkSmartPointer<vtkActor> actor(float width) const {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points_);
    poly->SetLines(cells_);
    poly->GetCellData()->SetScalars(colours_);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUseCellData();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(width);
    actor->GetProperty()->SetLighting(false);
    return actor;
  }

 private:
  vtkSmartPointer<vtkPoints> points_ = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> cells_ = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkUnsignedCharArray> colours_ = [] {
    auto c = vtkSmartPointer<vtkUnsignedCharArray>::New();
    c->SetNumberOfComponents(3);
    return c;
  }();
};

// A closed surface of quads (4 point indices each) over `corners`.
vtkSmartPointer<vtkActor> quadsActor(const std::vector<Eigen::Vector3d>& corners,
                                     const std::vector<std::array<vtkIdType, 4>>& quads,
                                     const Colour& colour, double opacity) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (const Eigen::Vector3d& p : corners) points->InsertNextPoint(p.data());
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& q : quads) cells->InsertNextCell(4, q.data());
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(cells);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->SetAmbient(0.5);
  actor->GetProperty()->SetDiffuse(0.5);
  return actor;
}

// Where the rays through the image corners meet the table (at most `far_mm` along the ray).
std::vector<Eigen::Vector3d> cornersOnTable(const core::PinholeCamera& c, double far_mm) {
  const double w = c.image_size.width - 1.0, h = c.image_size.height - 1.0;
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector2d& px : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                    Eigen::Vector2d(w, h), Eigen::Vector2d(0, h)}) {
    const core::Ray ray = c.backProject(px);
    const double dz = ray.direction.z();
    const double s = dz < -1e-9 ? std::min(-ray.origin.z() / dz, far_mm) : far_mm;
    out.push_back(ray.at(s));
  }
  return out;
}

}  // namespace

Scene3d::Scene3d() : renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  renderer_->SetBackground(Scene3dColours::kBackground[0], Scene3dColours::kBackground[1],
                           Scene3dColours::kBackground[2]);
  setView(View::Top);
}

Scene3d::~Scene3d() = default;

vtkRenderer* Scene3d::renderer() const {
  return renderer_.Get();
}

void Scene3d::setCalibration(const core::StereoCalibration& calibration) {
  for (const auto& a : setup_actors_) renderer_->RemoveActor(a);
  setup_actors_.clear();
  calibration_ = calibration;

  // The table: what the left camera sees of it (a hand must lie there to be detected).
  table_area_ = cornersOnTable(calibration.left, 5000.0);
  setup_actors_.push_back(quadsActor(table_area_, {{0, 1, 2, 3}}, Scene3dColours::kTable, 1.0));

  Lines lines;
  for (const auto& [camera, colour] :
       {std::pair{&calibration.left, Scene3dColours::kFrustumLeft},
        std::pair{&calibration.right, Scene3dColours::kFrustumRight}}) {
    const Eigen::Vector3d eye = camera->centre();
    const auto corners = cornersOnTable(*camera, 5000.0);
    for (std::size_t i = 0; i < corners.size(); ++i) {
      lines.add(eye, corners[i], colour);
      lines.add(corners[i], corners[(i + 1) % corners.size()], colour);
    }
  }
  setup_actors_.push_back(lines.actor(1.5f));
  // The robot base frame (table_to_robot): arrows x red, y green, z blue (lines of more than one
  // pixel are not drawn by every OpenGL core profile).
  const Eigen::Matrix4d robot_to_table = calibration.table_to_robot.inverse();
  Eigen::Matrix4d x_to_axis[3];  // the arrow source points along its x: onto each robot axis
  x_to_axis[0].setIdentity();
  x_to_axis[1] << 0, -1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  x_to_axis[2] << 0, 0, -1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1;
  for (int axis = 0; axis < 3; ++axis) {
    auto arrow = vtkSmartPointer<vtkArrowSource>::New();
    arrow->SetShaftResolution(16);
    arrow->SetTipResolution(16);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(arrow->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const Eigen::Matrix4d pose =
        robot_to_table * x_to_axis[axis] *
        Eigen::Vector4d(kRobotAxisMm, kRobotAxisMm, kRobotAxisMm, 1.0).asDiagonal();
    auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) matrix->SetElement(r, c, pose(r, c));
    actor->SetUserMatrix(matrix);
    const Colour& rgb = Scene3dColours::kRobotAxes[static_cast<std::size_t>(axis)];
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    actor->GetProperty()->SetAmbient(0.45);
    actor->GetProperty()->SetDiffuse(0.55);
    actor->GetProperty()->SetSpecular(0.0);
    setup_actors_.push_back(actor);
  }
  for (const auto& a : setup_actors_) renderer_->AddActor(a);
}

void Scene3d::removeResultActors() {
  for (const auto& a : result_actors_) renderer_->RemoveActor(a);
  for (const auto& l : labels_) renderer_->RemoveActor(l);
  result_actors_.clear();
  labels_.clear();
  joint_states_.clear();
  stable_joints_ = settling_joints_ = unusable_joints_ = footprints_ = 0;
}

void Scene3d::clearResult() {
  removeResultActors();
}

const std::array<double, 3>& Scene3d::colour(JointState state) {
  switch (state) {
    case JointState::Stable:
      return Scene3dColours::kStableJoint;
    case JointState::Settling:
      return Scene3dColours::kSettlingJoint;
    case JointState::Unusable:
      break;
  }
  return Scene3dColours::kUnusableJoint;
}

void Scene3d::setResult(const core::StereoResult& result,
                        const std::vector<core::JointStability>& stability,
                        const core::TargetOptions& options) {
  removeResultActors();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t i = 0; i < result.joints.size(); ++i) {
    const core::StereoJoint& j = result.joints[i];
    if (!j.triangulated) {
      joint_states_.push_back(std::nullopt);
      continue;
    }
    const JointState state = !j.usable ? JointState::Unusable
                             : i < stability.size() && stability[i] == core::JointStability::Stable
                                 ? JointState::Stable
                                 : JointState::Settling;
    joint_states_.push_back(state);
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetCenter(j.table_mm.x(), j.table_mm.y(), j.table_mm.z());
    sphere->SetRadius(kJointRadiusMm);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const Colour& rgb = colour(state);
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    // Ambient + diffuse = 1: the point facing the headlight has the colour itself.
    actor->GetProperty()->SetAmbient(0.45);
    actor->GetProperty()->SetDiffuse(0.55);
    actor->GetProperty()->SetSpecular(0.0);
    result_actors_.push_back(actor);
    (state == JointState::Stable     ? stable_joints_
     : state == JointState::Settling ? settling_joints_
                                     : unusable_joints_) += 1;
    sum += j.table_mm;
    ++n;

    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(j.name().c_str());
    // Beside the sphere on screen, whichever way the view looks.
    label->SetPosition(j.table_mm.x(), j.table_mm.y(), j.table_mm.z());
    label->SetDisplayOffset(8, 8);
    label->GetTextProperty()->SetFontSize(10);
    label->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    labels_.push_back(label);
  }
  if (n > 0) result_centre_ = sum / n;

  // Finger polylines through the usable joints, tip first.
  Lines fingers;
  for (int f = 0; f < core::kFingerCount; ++f) {
    const core::StereoJoint* previous = nullptr;
    for (const core::JointKind kind :
         {core::JointKind::Tip, core::JointKind::Dip, core::JointKind::Pip, core::JointKind::Mcp}) {
      const core::StereoJoint* j = result.joint(static_cast<core::Finger>(f), kind);
      if (!j || !j->usable) continue;
      if (previous) fingers.add(previous->table_mm, j->table_mm, Scene3dColours::kFinger);
      previous = j;
    }
  }
  if (!fingers.empty()) result_actors_.push_back(fingers.actor(3.0f));

  // Probe footprints: the 58 x 13 mm rectangle on the skin, raised into a thin box.
  for (const core::ScanTarget& t : result.targets) {
    if (!t.usable) continue;
    const auto corners = core::probeFootprint(t, options);
    std::vector<Eigen::Vector3d> box(corners.begin(), corners.end());
    for (const Eigen::Vector3d& c : corners)
      box.push_back(c + kFootprintThicknessMm * t.normal_table);
    result_actors_.push_back(quadsActor(
        box, {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}},
        Scene3dColours::kFootprint, kFootprintOpacity));
    ++footprints_;
  }
  for (const auto& a : result_actors_) renderer_->AddActor(a);
  for (const auto& l : labels_) renderer_->AddActor(l);
}

void Scene3d::setView(View view) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  constexpr double kViewAngleDeg = 30.0;
  constexpr double kPi = 3.14159265358979323846;
  // The table area's centre and its size along y (the view's vertical in the top view).
  Eigen::Vector3d centre = result_centre_;
  double height = 250.0;
  if (!table_area_.empty()) {
    Eigen::Vector3d lo = table_area_[0], hi = table_area_[0];
    for (const auto& p : table_area_) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    centre = 0.5 * (lo + hi);
    height = std::max(hi.y() - lo.y(), 0.75 * (hi.x() - lo.x()));
  }
  const double distance = 1.05 * height / (2.0 * std::tan(0.5 * kViewAngleDeg * kPi / 180.0));
  if (view == View::Camera && calibration_) {
    const core::PinholeCamera& c = calibration_->left;
    const Eigen::Vector3d eye = c.centre();
    const Eigen::Vector3d forward = c.R.transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up = -(c.R.transpose() * Eigen::Vector3d::UnitY());
    const double to_table = forward.z() < -1e-3 ? -eye.z() / forward.z() : 500.0;
    const Eigen::Vector3d focus = eye + forward * to_table;
    camera->SetPosition(eye.x(), eye.y(), eye.z());
    camera->SetFocalPoint(focus.x(), focus.y(), focus.z());
    camera->SetViewUp(up.x(), up.y(), up.z());
    camera->SetViewAngle(2.0 * std::atan(0.5 * c.image_size.height / c.fy) * 180.0 / kPi);
  } else if (view == View::Side) {
    // Onto the hand when one is shown, from closer: its joints' heights are what a side view is
    // for.
    const bool hand = usableJointCount() + unusable_joints_ > 0;
    const Eigen::Vector3d focus = hand ? result_centre_ : centre;
    const double d = hand ? 0.55 * distance : distance;
    const double a = 30.0 * kPi / 180.0;
    camera->SetFocalPoint(focus.x(), focus.y(), focus.z());
    camera->SetPosition(focus.x(), focus.y() - d * std::cos(a), focus.z() + d * std::sin(a));
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(kViewAngleDeg);
  } else {
    camera->SetFocalPoint(centre.x(), centre.y(), centre.z());
    camera->SetPosition(centre.x(), centre.y(), centre.z() + distance);
    camera->SetViewUp(0, 1, 0);
    camera->SetViewAngle(kViewAngleDeg);
  }
  renderer_->ResetCameraClippingRange();
}

}  // namespace fj::ui
