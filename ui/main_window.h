// The operator's main window: the live view in the middle, docks for the detection panel and the
// session, menus and toolbar for every command, a status bar with the rates and stage times.
// The workflow itself lives in ScanController; the window only wires views and actions.
#pragma once

#include <QLabel>
#include <QMainWindow>
#include <QPointer>
#include <memory>

#include "live_view.h"
#include "scan_controller.h"

class QListWidget;
class QActionGroup;

namespace fj::ui {

class DetectionPanel;
class EvaluationView;
class LabellingWindow;
class PatientWindow;
class SettingsDialog;
class StereoMode;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ScanController& controller() { return controller_; }
  LiveView* liveView() const { return view_; }
  PatientWindow* patientWindow() const { return patient_; }
  DetectionPanel* detectionPanel() const { return panel_; }
  EvaluationView* evaluationView() const { return evaluation_; }
  LabellingWindow* labellingWindow() const { return labelling_window_; }
  // Adds a dock from another mode (labelling, 3D view, evaluation) to the window and its View menu.
  void addModeDock(QDockWidget* dock, Qt::DockWidgetArea area);
  QMenu* toolsMenu() const { return tools_menu_; }
  QMenu* sourceMenu() const { return source_menu_; }
  StereoMode* stereoMode() const { return stereo_; }
  // Ends the run without questions (SIGTERM): keeps the settings, stops the source and closes the
  // patient window. Unsaved joint sets are not asked about.
  void endWithoutQuestions();
  // A problem found while starting (stored settings or calibration that cannot be used): a
  // message box that stays until dismissed, opened once the window runs and not blocking it, and
  // the status bar's message.
  void reportStartupProblem(const QString& title, const QString& text);

 public slots:
  void startDemo();
  void startCamera();
  void startSideBySideCamera();
  void startVideo();
  void startFolder();
  void startFolderPath(const QString& folder, double fps);
  void captureBackground();
  void openSettings();
  void openLabelling();  // Tools > Labelling tool
  void newSession();
  void openSession();
  bool saveSession();
  bool saveSessionAs();
  void showPatientWindow(bool full_screen);

 protected:
  void closeEvent(QCloseEvent*) override;
  void changeEvent(QEvent*) override;

 private:
  void buildActions();
  void retranslate();
  void onFrame(const QImage& image, const ProcessedFrame& frame);
  void onStableSet(int index);
  void refreshSessionList();
  void setLayer(bool Layers::*member, bool on);
  void restoreSettings();
  void saveSettings() const;
  void applyStoredOptions();

  ScanController controller_;
  LiveView* view_ = nullptr;
  DetectionPanel* panel_ = nullptr;
  EvaluationView* evaluation_ = nullptr;
  LabellingWindow* labelling_window_ = nullptr;
  PatientWindow* patient_ = nullptr;
  QListWidget* sets_ = nullptr;
  QLabel* ready_label_ = nullptr;
  QLabel* rates_ = nullptr;
  QLabel* times_ = nullptr;
  QLabel* source_label_ = nullptr;
  QMenu* view_menu_ = nullptr;
  QMenu* tools_menu_ = nullptr;
  QMenu* source_menu_ = nullptr;
  StereoMode* stereo_ = nullptr;
  QPointer<SettingsDialog> settings_;
  struct Ui;
  std::unique_ptr<Ui> ui_;
};

}  // namespace fj::ui
