// The 3D view: a Qt 6 QOpenGLWidget that renders the Scene3d through VTK's
// vtkGenericOpenGLRenderWindow (VTK's own Qt widgets are built for Qt 5 on Debian 12; see the
// GUIDE). Mouse: left drag rotates, right drag or the wheel zooms, middle drag (or shift + left)
// pans. Updates are throttled: setResult() renders at most every `kMinFrameIntervalMs`, so a
// fast detection stream does not slow the 2D view. Needs an OpenGL 3.2 core context (the default
// surface format set before the QApplication); use openGLAvailable() before creating it.
#pragma once

#include <vtkSmartPointer.h>

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>
#include <optional>

#include "view3d/scene3d.h"

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;

namespace fj::ui {

// Whether this platform can create the OpenGL context the view needs (false under the offscreen
// and minimal platforms, and without an OpenGL 3.2 driver).
bool openGLAvailable();

class View3dWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  static constexpr int kMinFrameIntervalMs = 100;

  explicit View3dWidget(QWidget* parent = nullptr);
  ~View3dWidget() override;

  Scene3d& scene() { return scene_; }
  // `reset_view`: look at the new setup from the top (else the user's view stays, e.g. when only
  // the robot base frame changed).
  void setCalibration(const core::StereoCalibration& calibration, bool reset_view = true);
  // `stability`: the per-joint states of the frame (StabilityUpdate::joints), see Scene3d.
  void setResult(const core::StereoResult& result,
                 const std::vector<core::JointStability>& stability = {});
  void clearResult();
  void setView(Scene3d::View view);

  // The widget's pixel (logical px, origin top-left) showing a table point with the current
  // camera; nothing before the first resize or for points behind the camera.
  std::optional<QPointF> project(const Eigen::Vector3d& table_mm) const;
  // Renders now and saves the framebuffer as PNG; returns false if it could not be written.
  bool saveSnapshot(const QString& path);

  QSize sizeHint() const override { return {480, 360}; }

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void scheduleRender();
  void forward(QMouseEvent* event, unsigned long vtk_event);

  Scene3d scene_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  QTimer throttle_;
  QElapsedTimer since_render_;
  bool first_view_pending_ = true;
};

}  // namespace fj::ui
