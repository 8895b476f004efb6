#include "stereo_mode.h"

#include <QAction>
#include <QDockWidget>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "main_window.h"
#include "robot_frame_dialog.h"
#include "settings_keys.h"
#include "stereo_calibration_dialog.h"
#if defined(FJ_HAVE_VIEW3D)
#include "view3d/view3d_legend.h"
#include "view3d/view3d_widget.h"
#endif

namespace fj::ui {

StereoMode::StereoMode(MainWindow& window)
    : QObject(&window), window_(window), controller_(window.controller().pipeline()) {
  auto* box = new QWidget(&window);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* bar = new QToolBar(box);
  layout->addWidget(bar);
#if defined(FJ_HAVE_VIEW3D)
  if (openGLAvailable()) view_ = new View3dWidget(box);
#endif
  if (view_) {
    layout->addWidget(view_, 1);
    legend_ = new View3dLegend(box);
    legend_->setContentsMargins(6, 2, 6, 2);
    layout->addWidget(legend_);
    top_ = bar->addAction(QString(), this, [this] { view_->setView(Scene3d::View::Top); });
    side_ = bar->addAction(QString(), this, [this] { view_->setView(Scene3d::View::Side); });
    camera_ = bar->addAction(QString(), this, [this] { view_->setView(Scene3d::View::Camera); });
    snapshot_ = bar->addAction(QString(), this, [this] {
      const QString path = QFileDialog::getSaveFileName(
          &window_, tr("Save 3D snapshot"), QStringLiteral("view3d.png"), tr("PNG image (*.png)"));
      if (!path.isEmpty() && !view_->saveSnapshot(path))
        QMessageBox::warning(&window_, tr("3D view"), tr("Cannot write %1.").arg(path));
    });
  } else {
    bar->hide();
    unavailable_ = new QLabel(box);
    unavailable_->setWordWrap(true);
    unavailable_->setAlignment(Qt::AlignCenter);
    layout->addWidget(unavailable_, 1);
  }
  dock_ = new QDockWidget(&window);
  dock_->setObjectName(QStringLiteral("View3dDock"));
  dock_->setWidget(box);
  window.addModeDock(dock_, Qt::BottomDockWidgetArea);
  // Without a stereo calibration there is nothing to show in 3D: the dock appears when one is
  // loaded (View > 3D view opens it at any time; the window's saved layout is restored after this).
  dock_->hide();

  load_ = window.sourceMenu()->addAction(QString(), this, [this] {
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(
        &window_, tr("Load stereo calibration"),
        QFileInfo(settings.value(keys::kStereoCalibration).toString()).path(),
        tr("Calibration (*.yaml *.yml);;All files (*)"));
    if (!path.isEmpty()) loadCalibrationFile(path);
  });
  QMenu* tools = window.toolsMenu();
  tools->addSeparator();
  wizard_ = tools->addAction(QString(), this, [this] { openWizard(); });
  robot_frame_ = tools->addAction(QString(), this, [this] { openRobotFrameDialog(); });
  publish_ = tools->addAction(QString());
  publish_->setCheckable(true);
  connect(publish_, &QAction::triggered, this, [this](bool on) { setPublishing(on); });
  export_ = tools->addAction(QString(), this, [this] {
    QSettings settings;
    const QString path = QFileDialog::getSaveFileName(
        &window_, tr("Export scan targets"),
        settings.value(keys::kLastTargetsDir).toString() + QStringLiteral("/targets.json"),
        tr("JSON (*.json)"));
    if (path.isEmpty()) return;
    settings.setValue(keys::kLastTargetsDir, QFileInfo(path).path());
    exportTargetsTo(path);
  });

  connect(&window.controller(), &ScanController::frameReady, this,
          [this](const QImage&, const ProcessedFrame& frame) {
            controller_.onFrame(frame);
#if defined(FJ_HAVE_VIEW3D)
            if (view_ && frame.stereo) {
              view_->setResult(*frame.stereo, frame.stability.joints);
              legend_->setState(view_->scene(), frame.stability);
            }
#endif
          });
  connect(
      &controller_, &StereoController::stableTargets, this, [this](int usable, quint64 sequence) {
        showStatus(
            sequence > 0
                ? tr("Stable 3D joint set: %1 usable scan targets, sent to the robot (message %2).")
                      .arg(usable)
                      .arg(sequence)
                : tr("Stable 3D joint set: %1 usable scan targets.").arg(usable));
      });
  connect(&controller_, &StereoController::calibrationChanged, this, [this](bool loaded) {
#if defined(FJ_HAVE_VIEW3D)
    if (view_ && loaded) view_->setCalibration(*controller_.calibration());
    if (view_ && !loaded) {
      view_->clearResult();
      legend_->clearState();
    }
#endif
    if (loaded) dock_->show();
    export_->setEnabled(loaded);
    robot_frame_->setEnabled(loaded);
    if (robot_dialog_) robot_dialog_->close();  // it edits the calibration it was opened on
  });
  connect(&controller_, &StereoController::tableToRobotChanged, this, [this] {
#if defined(FJ_HAVE_VIEW3D)
    if (view_) view_->setCalibration(*controller_.calibration(), false);
#endif
    showStatus(tr("Robot base frame saved in %1: the 3D view and the scan targets use it.")
                   .arg(QFileInfo(controller_.calibrationPath()).fileName()));
  });
  window.installEventFilter(this);
  retranslate();

  QSettings settings;
  export_->setEnabled(false);
  robot_frame_->setEnabled(false);
  const QString stored = settings.value(keys::kStereoCalibration).toString();
  if (!stored.isEmpty()) {
    const QString error = controller_.loadCalibration(stored);
    if (!error.isEmpty()) window_.reportStartupProblem(tr("Stereo calibration"), error);
  }
  if (settings.value(keys::kRobotPublish, false).toBool()) setPublishing(true, true);
}

StereoMode::~StereoMode() = default;

void StereoMode::showStatus(const QString& message) {
  window_.statusBar()->showMessage(message, 8000);
}

void StereoMode::loadCalibrationFile(const QString& path) {
  const QString error = controller_.loadCalibration(path);
  if (!error.isEmpty()) {
    QMessageBox::warning(&window_, tr("Stereo calibration"), error);
    return;
  }
  QSettings().setValue(keys::kStereoCalibration, path);
  showStatus(tr("Stereo calibration %1 loaded (baseline %2 mm): stereo sources are triangulated.")
                 .arg(QFileInfo(path).fileName())
                 .arg(controller_.calibration()->baselineMm(), 0, 'f', 1));
}

void StereoMode::setPublishing(bool on, bool from_settings) {
  QSettings settings;
  const QString address =
      settings.value(keys::kRobotAddress, QStringLiteral("127.0.0.1")).toString();
  const int port = settings.value(keys::kRobotPort, TargetPublisher::kDefaultPort).toInt();
  bool ok = port >= 0 && port < 65536;  // 0: a free port chosen by the system
  if (ok) ok = controller_.setPublishing(on, address, static_cast<quint16>(port));
  const bool listening = controller_.publishing();
  publish_->setChecked(listening);
  if (!from_settings) settings.setValue(keys::kRobotPublish, listening);
  if (!ok) {
    const QString why = port >= 0 && port < 65536
                            ? controller_.publishError()
                            : tr("The robot port %1 in the settings is not a TCP port.").arg(port);
    if (from_settings)
      showStatus(tr("Scan targets are not published to the robot: %1").arg(why));
    else
      QMessageBox::warning(&window_, tr("Robot interface"), why);
    return;
  }
  showStatus(listening ? tr("Publishing scan targets to the robot on %1 port %2.")
                             .arg(controller_.publisher().address().toString())
                             .arg(controller_.publisher().port())
                       : tr("Stopped publishing scan targets."));
}

void StereoMode::exportTargetsTo(const QString& path) {
  const QString error = controller_.exportTargets(path);
  if (!error.isEmpty()) {
    QMessageBox::warning(&window_, tr("Export scan targets"), error);
    return;
  }
  showStatus(tr("Scan targets written to %1.").arg(path));
}

StereoCalibrationDialog* StereoMode::openWizard() {
  if (!dialog_) {
    dialog_ = new StereoCalibrationDialog(&window_);
    dialog_->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog_, &StereoCalibrationDialog::calibrationSaved, this,
            &StereoMode::loadCalibrationFile);
  }
  dialog_->show();
  dialog_->raise();
  return dialog_;
}

RobotFrameDialog* StereoMode::openRobotFrameDialog() {
  const auto calibration = controller_.calibration();
  if (!calibration) {
    QMessageBox::information(&window_, tr("Robot base frame"),
                             tr("Load a stereo calibration first: the robot base frame is "
                                "stored in it."));
    return nullptr;
  }
  if (!robot_dialog_) {
    robot_dialog_ = new RobotFrameDialog(
        calibration->table_to_robot, controller_.calibrationPath(),
        [this](const Eigen::Matrix4d& T) { return controller_.setTableToRobot(T); }, &window_);
    robot_dialog_->setAttribute(Qt::WA_DeleteOnClose);
  }
  robot_dialog_->show();
  robot_dialog_->raise();
  return robot_dialog_;
}

bool StereoMode::eventFilter(QObject* watched, QEvent* event) {
  if (watched == &window_ && event->type() == QEvent::LanguageChange) retranslate();
  return QObject::eventFilter(watched, event);
}

void StereoMode::retranslate() {
  dock_->setWindowTitle(tr("3D view"));
  load_->setText(tr("Load stereo &calibration…"));
  wizard_->setText(tr("Stereo calibration &wizard…"));
  robot_frame_->setText(tr("&Robot base frame…"));
  robot_frame_->setToolTip(
      tr("The transform from the table frame to the robot base frame (a hand-eye calibration)"));
  publish_->setText(tr("&Publish targets to robot"));
  export_->setText(tr("E&xport targets…"));
  if (top_) {
    top_->setText(tr("Top"));
    side_->setText(tr("Side"));
    camera_->setText(tr("Camera"));
    snapshot_->setText(tr("Snapshot…"));
  }
  if (unavailable_)
    unavailable_->setText(tr("The 3D view is unavailable: this display offers no OpenGL 3.2."));
}

}  // namespace fj::ui
