#include "view3d/view3d_widget.h"

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <QGuiApplication>
#include <QImage>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>

namespace fj::ui {

bool openGLAvailable() {
  const QString platform = QGuiApplication::platformName();
  if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal")) return false;
  QOpenGLContext context;
  QSurfaceFormat format = QSurfaceFormat::defaultFormat();
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  context.setFormat(format);
  if (!context.create()) return false;
  const auto version = context.format().version();
  return version >= qMakePair(3, 2);
}

View3dWidget::View3dWidget(QWidget* parent)
    : QOpenGLWidget(parent),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
  window_->AddRenderer(scene_.renderer());
  window_->SetMultiSamples(0);
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff();  // Qt decides when to paint (update())
  auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
  interactor_->SetInteractorStyle(style);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  throttle_.setSingleShot(true);
  connect(&throttle_, &QTimer::timeout, this, qOverload<>(&QWidget::update));
  since_render_.start();
}

View3dWidget::~View3dWidget() {
  if (!context()) return;  // never shown: VTK holds no GL resources
  // VTK releases its GL resources in the context they were made in.
  makeCurrent();
  window_->Finalize();
  doneCurrent();
}

void View3dWidget::setCalibration(const core::StereoCalibration& calibration, bool reset_view) {
  scene_.setCalibration(calibration);
  if (reset_view || first_view_pending_) scene_.setView(Scene3d::View::Top);
  first_view_pending_ = false;
  update();
}

void View3dWidget::setResult(const core::StereoResult& result,
                             const std::vector<core::JointStability>& stability) {
  scene_.setResult(result, stability);
  if (first_view_pending_ && !scene_.hasCalibration()) {
    scene_.setView(Scene3d::View::Top);
    first_view_pending_ = false;
  }
  scheduleRender();
}

void View3dWidget::clearResult() {
  scene_.clearResult();
  scheduleRender();
}

void View3dWidget::setView(Scene3d::View view) {
  scene_.setView(view);
  update();
}

void View3dWidget::scheduleRender() {
  if (throttle_.isActive()) return;
  const qint64 wait = kMinFrameIntervalMs - since_render_.elapsed();
  throttle_.start(static_cast<int>(std::max<qint64>(0, wait)));
}

std::optional<QPointF> View3dWidget::project(const Eigen::Vector3d& table_mm) const {
  const int* size = window_->GetSize();
  if (!size || size[0] <= 0 || size[1] <= 0) return std::nullopt;
  // The camera's own matrices (vtkRenderer::WorldToDisplay caches them between renders).
  vtkCamera* camera = scene_.renderer()->GetActiveCamera();
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(
      static_cast<double>(size[0]) / size[1], -1.0, 1.0);
  const double in[4] = {table_mm.x(), table_mm.y(), table_mm.z(), 1.0};
  double out[4];
  m->MultiplyPoint(in, out);
  if (out[3] <= 0.0) return std::nullopt;  // behind the camera
  const double x = out[0] / out[3], y = out[1] / out[3];
  const double dpr = devicePixelRatioF();
  // Normalised device coordinates [-1, 1], y up, to widget px with the origin at the top left.
  return QPointF(0.5 * (x + 1.0) * size[0] / dpr, 0.5 * (1.0 - y) * size[1] / dpr);
}

bool View3dWidget::saveSnapshot(const QString& path) {
  return grabFramebuffer().save(path, "PNG");
}

void View3dWidget::initializeGL() {
  window_->SetOwnContext(false);
  window_->OpenGLInitContext();
  interactor_->Initialize();
}

void View3dWidget::resizeGL(int w, int h) {
  const double dpr = devicePixelRatioF();
  const int pw = static_cast<int>(w * dpr), ph = static_cast<int>(h * dpr);
  window_->SetSize(pw, ph);
  interactor_->SetSize(pw, ph);
}

void View3dWidget::paintGL() {
  window_->SetReadyForRendering(true);
  window_->SetIsCurrent(true);
  window_->GetState()->Reset();
  window_->GetState()->ResetGLBlendFuncState();
  window_->SetFrameBlitModeToBlitToCurrent();
  scene_.renderer()->ResetCameraClippingRange();
  window_->Render();
  window_->SetReadyForRendering(false);
  // VTK leaves the alpha it blended with in the framebuffer (the translucent footprints, a clear
  // alpha of 0), which Qt would composite and grab as transparency: make every pixel opaque.
  QOpenGLFunctions* gl = context()->functions();
  gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  gl->glClearColor(0.f, 0.f, 0.f, 1.f);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  since_render_.restart();
}

void View3dWidget::forward(QMouseEvent* event, unsigned long vtk_event) {
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * dpr),
                                        static_cast<int>(p.y() * dpr),
                                        event->modifiers() & Qt::ControlModifier ? 1 : 0,
                                        event->modifiers() & Qt::ShiftModifier ? 1 : 0);
  interactor_->InvokeEvent(vtk_event, event);
  update();
}

void View3dWidget::mousePressEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      forward(event, vtkCommand::LeftButtonPressEvent);
      break;
    case Qt::RightButton:
      forward(event, vtkCommand::RightButtonPressEvent);
      break;
    case Qt::MiddleButton:
      forward(event, vtkCommand::MiddleButtonPressEvent);
      break;
    default:
      break;
  }
}

void View3dWidget::mouseReleaseEvent(QMouseEvent* event) {
  switch (event->button()) {
    case Qt::LeftButton:
      forward(event, vtkCommand::LeftButtonReleaseEvent);
      break;
    case Qt::RightButton:
      forward(event, vtkCommand::RightButtonReleaseEvent);
      break;
    case Qt::MiddleButton:
      forward(event, vtkCommand::MiddleButtonReleaseEvent);
      break;
    default:
      break;
  }
}

void View3dWidget::mouseMoveEvent(QMouseEvent* event) {
  forward(event, vtkCommand::MouseMoveEvent);
}

void View3dWidget::wheelEvent(QWheelEvent* event) {
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  interactor_->SetEventInformationFlipY(static_cast<int>(p.x() * dpr),
                                        static_cast<int>(p.y() * dpr));
  interactor_->InvokeEvent(event->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent
                                                       : vtkCommand::MouseWheelBackwardEvent,
                           event);
  update();
}

}  // namespace fj::ui
