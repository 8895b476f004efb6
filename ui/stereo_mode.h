// The stereo mode of the main window: the "3D view" dock (with the legend of the joint colours),
// "Load stereo calibration..." in the Source menu, and in the Tools menu the stereo calibration
// wizard, "Robot base frame..." (the calibration's table_to_robot), "Publish targets to robot" and
// "Export targets...". Owns the StereoController; the main window only creates it.
#pragma once

#include <QObject>
#include <QPointer>

#include "stereo_controller.h"

class QAction;
class QDockWidget;
class QLabel;

namespace fj::ui {

class MainWindow;
class RobotFrameDialog;
class StereoCalibrationDialog;
class View3dLegend;
class View3dWidget;

class StereoMode : public QObject {
  Q_OBJECT
 public:
  // Adds the dock and the actions to `window` and restores the stored calibration and robot
  // settings (publishing stays off unless the settings switch it on).
  explicit StereoMode(MainWindow& window);
  ~StereoMode() override;

  StereoController& controller() { return controller_; }
  QDockWidget* dock() const { return dock_; }
  View3dWidget* view() const { return view_; }  // null when OpenGL is unavailable
  QAction* loadCalibrationAction() const { return load_; }
  QAction* wizardAction() const { return wizard_; }
  QAction* robotFrameAction() const { return robot_frame_; }
  View3dLegend* legend() const { return legend_; }  // null when OpenGL is unavailable
  QAction* publishAction() const { return publish_; }
  QAction* exportAction() const { return export_; }

  // The commands behind the actions (also for tests).
  void loadCalibrationFile(const QString& path);
  // Tools > Publish targets to robot. At start (`from_settings`) a failure is a status message, not
  // a dialog (a dialog would hold up the start, and a headless run for ever), and the stored choice
  // stays as the user set it.
  void setPublishing(bool on, bool from_settings = false);
  void exportTargetsTo(const QString& path);
  StereoCalibrationDialog* openWizard();
  // The robot base frame dialog on the loaded calibration (null, with a message, without one).
  RobotFrameDialog* openRobotFrameDialog();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void retranslate();
  void showStatus(const QString& message);

  MainWindow& window_;
  StereoController controller_;
  QDockWidget* dock_ = nullptr;
  View3dWidget* view_ = nullptr;
  View3dLegend* legend_ = nullptr;
  QLabel* unavailable_ = nullptr;
  QAction *load_ = nullptr, *wizard_ = nullptr, *robot_frame_ = nullptr, *publish_ = nullptr,
          *export_ = nullptr;
  QAction *top_ = nullptr, *side_ = nullptr, *camera_ = nullptr, *snapshot_ = nullptr;
  QPointer<StereoCalibrationDialog> dialog_;
  QPointer<RobotFrameDialog> robot_dialog_;
};

}  // namespace fj::ui
