#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFormLayout>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QTimer>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include "background_dialog.h"
#include "detection_panel.h"
#include "detector/errors.h"
#include "evaluation_view.h"
#include "labelling/labelling_window.h"
#include "language.h"
#include "patient_window.h"
#include "settings_dialog.h"
#include "settings_keys.h"
#include "sources/demo_source.h"
#include "stereo_mode.h"

namespace fj::ui {

// Actions whose texts change with the language.
struct MainWindow::Ui {
  QMenu *file, *source, *view, *scan, *tools, *help;
  QToolBar* toolbar;
  QAction *new_session, *open_session, *save_session, *save_as, *record, *quit;
  QAction *demo, *camera, *sbs, *video, *folder, *retry;
  QAction *zoom_in, *zoom_out, *zoom_fit, *zoom_1, *patient, *patient_full, *speech, *mirror;
  QAction *capture_bg, *clear_bg, *either, *left, *right, *settings, *about, *shortcuts;
  std::vector<std::pair<QAction*, bool Layers::*>> layers;
  QDockWidget *panel_dock, *session_dock, *eval_dock;
  QAction* evaluate;
  QAction* labelling;
};

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), ui_(std::make_unique<Ui>()) {
  setObjectName(QStringLiteral("MainWindow"));
  view_ = new LiveView(this);
  setCentralWidget(view_);
  // The side panels keep the window's full height; a bottom dock (evaluation, 3D view) spans the
  // live view only, so the joint table is not squeezed to a row when one opens.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

  panel_ = new DetectionPanel(this);
  ui_->panel_dock = new QDockWidget(this);
  ui_->panel_dock->setObjectName(QStringLiteral("DetectionDock"));
  ui_->panel_dock->setWidget(panel_);
  addDockWidget(Qt::RightDockWidgetArea, ui_->panel_dock);

  auto* session_box = new QWidget(this);
  auto* sl = new QVBoxLayout(session_box);
  ready_label_ = new QLabel(session_box);
  ready_label_->setAlignment(Qt::AlignCenter);
  sets_ = new QListWidget(session_box);
  sl->addWidget(ready_label_);
  sl->addWidget(sets_, 1);
  ui_->session_dock = new QDockWidget(this);
  ui_->session_dock->setObjectName(QStringLiteral("SessionDock"));
  ui_->session_dock->setWidget(session_box);
  addDockWidget(Qt::RightDockWidgetArea, ui_->session_dock);

  evaluation_ = new EvaluationView(this);
  ui_->eval_dock = new QDockWidget(this);
  ui_->eval_dock->setObjectName(QStringLiteral("EvaluationDock"));
  ui_->eval_dock->setWidget(evaluation_);
  addDockWidget(Qt::BottomDockWidgetArea, ui_->eval_dock);
  ui_->eval_dock->hide();

  patient_ = new PatientWindow(nullptr);
  rates_ = new QLabel(this);
  times_ = new QLabel(this);
  source_label_ = new QLabel(this);
  statusBar()->addWidget(source_label_, 1);
  // A temporary message takes the source label's place instead of being drawn over it.
  connect(statusBar(), &QStatusBar::messageChanged, source_label_,
          [this](const QString& message) { source_label_->setVisible(message.isEmpty()); });
  statusBar()->addPermanentWidget(rates_);
  statusBar()->addPermanentWidget(times_);

  buildActions();
  retranslate();

  connect(&controller_, &ScanController::frameReady, this, &MainWindow::onFrame);
  connect(&controller_, &ScanController::stableSetRecorded, this, &MainWindow::onStableSet);
  connect(&controller_, &ScanController::sessionChanged, this, &MainWindow::refreshSessionList);
  connect(&controller_, &ScanController::readyToScanChanged, this, [this](bool ready) {
    ready_label_->setText(ready ? tr("READY TO SCAN") : tr("Not ready"));
    ready_label_->setStyleSheet(
        ready
            ? QStringLiteral(
                  "QLabel { background: #009E73; color: white; font-weight: bold; padding: 6px; }")
            : QStringLiteral("QLabel { background: #444; color: #ddd; padding: 6px; }"));
    if (!ready && !controller_.session().stable_sets.isEmpty())
      statusBar()->showMessage(tr("The hand moved: the recorded joint set is no longer current."),
                               5000);
  });
  connect(&controller_, &ScanController::sourceProblem, this, [this](const QString& m) {
    view_->setMessage(m);
    source_label_->setText(m);
    // Without frames nothing is held still: the panel and the patient are told no hand is seen,
    // not left on the last frame's "Holding still".
    const core::StabilityUpdate none;
    panel_->setDetection(core::DetectionResult{}, none);
    patient_->setFrame(QImage(), none);
  });
  connect(&controller_.pipeline(), &Pipeline::frameSkipped, this, [this](const QString& m) {
    statusBar()->showMessage(tr("Skipped a file that could not be read: %1").arg(m), 10000);
  });
  connect(&controller_, &ScanController::sourceRecovered, this,
          [this] { source_label_->setText(controller_.pipeline().sourceDescription()); });
  connect(&controller_.pipeline(), &Pipeline::recordingFailed, this, [this](const QString& m) {
    ui_->record->setChecked(false);
    QMessageBox::warning(this, tr("Recording"), m);
  });
  connect(panel_, &DetectionPanel::expectedHandChanged, this, [this] {
    controller_.setExpectedHand(panel_->expectedHand());
    patient_->setExpectedHand(panel_->expectedHand());
  });
  controller_.setAutoRetry(3000);
  stereo_ = new StereoMode(*this);  // before restoreSettings(): its dock's place is restored too
  restoreSettings();
  applyStoredOptions();
  refreshSessionList();
  ready_label_->setText(tr("Not ready"));
}

MainWindow::~MainWindow() {
  controller_.stopSource();
  delete patient_;
}

void MainWindow::buildActions() {
  Ui& u = *ui_;
  u.file = menuBar()->addMenu(QString());
  u.new_session = u.file->addAction(QString(), QKeySequence::New, this, &MainWindow::newSession);
  u.open_session = u.file->addAction(QString(), QKeySequence::Open, this, &MainWindow::openSession);
  u.save_session =
      u.file->addAction(QString(), QKeySequence::Save, this, [this] { saveSession(); });
  u.save_as = u.file->addAction(QString(), QKeySequence::SaveAs, this, [this] { saveSessionAs(); });
  u.file->addSeparator();
  u.record = u.file->addAction(QString());
  u.record->setCheckable(true);
  connect(u.record, &QAction::toggled, this, [this](bool on) {
    if (on && controller_.sessionFolder().isEmpty() && !saveSessionAs()) {
      ui_->record->setChecked(false);
      return;
    }
    controller_.setRecording(on);
  });
  u.file->addSeparator();
  u.quit = u.file->addAction(QString(), QKeySequence::Quit, this, &QWidget::close);

  u.source = source_menu_ = menuBar()->addMenu(QString());
  u.demo = u.source->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_D), this,
                               &MainWindow::startDemo);
  u.camera = u.source->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_K), this,
                                 &MainWindow::startCamera);
  u.sbs = u.source->addAction(QString(), this, &MainWindow::startSideBySideCamera);
  u.video = u.source->addAction(QString(), this, &MainWindow::startVideo);
  u.folder = u.source->addAction(QString(), this, &MainWindow::startFolder);
  u.source->addSeparator();
  u.retry = u.source->addAction(QString(), QKeySequence::Refresh, &controller_,
                                &ScanController::retrySource);

  u.view = view_menu_ = menuBar()->addMenu(QString());
  const std::pair<bool Layers::*, QKeySequence> layer_defs[] = {
      {&Layers::hand_area, QKeySequence(Qt::Key_1)},
      {&Layers::centre_axes, QKeySequence(Qt::Key_2)},
      {&Layers::tips, QKeySequence(Qt::Key_3)},
      {&Layers::gaps, QKeySequence(Qt::Key_4)},
      {&Layers::finger_vectors, QKeySequence(Qt::Key_5)},
      {&Layers::joints, QKeySequence(Qt::Key_6)},
      {&Layers::labels, QKeySequence(Qt::Key_7)},
      {&Layers::working_area, QKeySequence(Qt::Key_8)},
      {&Layers::reasons, QKeySequence(Qt::Key_9)}};
  for (const auto& [member, key] : layer_defs) {
    QAction* a = u.view->addAction(QString());
    a->setCheckable(true);
    a->setChecked(view_->layers().*member);
    a->setShortcut(key);
    const auto m = member;
    connect(a, &QAction::toggled, this, [this, m](bool on) { setLayer(m, on); });
    u.layers.emplace_back(a, member);
  }
  u.view->addSeparator();
  u.zoom_in = u.view->addAction(QString(), QKeySequence::ZoomIn, view_, &LiveView::zoomIn);
  u.zoom_out = u.view->addAction(QString(), QKeySequence::ZoomOut, view_, &LiveView::zoomOut);
  u.zoom_fit =
      u.view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_0), view_, &LiveView::zoomToFit);
  u.zoom_1 = u.view->addAction(QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0), view_,
                               &LiveView::zoomOneToOne);
  u.view->addSeparator();
  u.patient = u.view->addAction(QString(), QKeySequence(Qt::Key_F9), this,
                                [this] { showPatientWindow(false); });
  u.patient_full = u.view->addAction(QString(), QKeySequence(Qt::SHIFT | Qt::Key_F9), this,
                                     [this] { showPatientWindow(true); });
  u.mirror = u.view->addAction(QString());
  u.mirror->setCheckable(true);
  u.mirror->setChecked(true);
  connect(u.mirror, &QAction::toggled, patient_, &PatientWindow::setMirrored);
  u.speech = u.view->addAction(QString());
  u.speech->setCheckable(true);
  connect(u.speech, &QAction::toggled, patient_, &PatientWindow::setSpeechEnabled);
  u.view->addSeparator();
  u.view->addAction(u.panel_dock->toggleViewAction());
  u.view->addAction(u.session_dock->toggleViewAction());
  u.view->addAction(u.eval_dock->toggleViewAction());

  u.scan = menuBar()->addMenu(QString());
  u.capture_bg = u.scan->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_B), this,
                                   &MainWindow::captureBackground);
  u.clear_bg = u.scan->addAction(QString(), this, [this] {
    controller_.pipeline().setBackground(cv::Mat());
    statusBar()->showMessage(tr("The table is now estimated from each frame."), 4000);
  });
  u.scan->addSeparator();
  auto* hands = new QActionGroup(this);
  u.either = u.scan->addAction(QString());
  u.left = u.scan->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_L));
  u.right = u.scan->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_R));
  for (QAction* a : {u.either, u.left, u.right}) {
    a->setCheckable(true);
    hands->addAction(a);
  }
  u.either->setChecked(true);
  connect(hands, &QActionGroup::triggered, this, [this](QAction* a) {
    panel_->setExpectedHand(a == ui_->left    ? std::optional(core::Handedness::Left)
                            : a == ui_->right ? std::optional(core::Handedness::Right)
                                              : std::nullopt);
  });

  u.tools = tools_menu_ = menuBar()->addMenu(QString());
  u.settings =
      u.tools->addAction(QString(), QKeySequence::Preferences, this, &MainWindow::openSettings);
  if (u.settings->shortcut().isEmpty())
    u.settings->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Comma));
  u.evaluate = u.tools->addAction(QString(), QKeySequence(Qt::CTRL | Qt::Key_E), this, [this] {
    ui_->eval_dock->show();
    ui_->eval_dock->raise();
  });
  u.labelling = u.tools->addAction(QString(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L), this,
                                   &MainWindow::openLabelling);

  u.help = menuBar()->addMenu(QString());
  u.shortcuts = u.help->addAction(QString(), QKeySequence::HelpContents, this, [this] {
    QString text;
    for (QMenu* m : {ui_->file, ui_->source, ui_->view, ui_->scan, ui_->tools})
      for (QAction* a : m->actions())
        if (!a->shortcut().isEmpty())
          text += QStringLiteral("%1\t%2\n")
                      .arg(a->shortcut().toString(QKeySequence::NativeText),
                           a->text().remove(QLatin1Char('&')));
    QMessageBox::information(this, tr("Keyboard shortcuts"), text);
  });
  u.about = u.help->addAction(QString(), this, [this] {
    QMessageBox::about(this, tr("About FingerJoint"),
                       tr("<b>FingerJoint %1</b><p>Finger joint detection for autonomous "
                          "rheumatoid-arthritis ultrasound "
                          "scans, after Iversen, Just and Savarimuthu (University of Southern "
                          "Denmark, Odense University "
                          "Hospital).</p>")
                           .arg(QApplication::applicationVersion()));
  });

  u.toolbar = addToolBar(QString());
  u.toolbar->setObjectName(QStringLiteral("MainToolbar"));
  for (QAction* a : {u.demo, u.camera, u.retry, u.capture_bg, u.patient, u.settings})
    u.toolbar->addAction(a);
}

void MainWindow::retranslate() {
  Ui& u = *ui_;
  setWindowTitle(tr("FingerJoint"));
  u.file->setTitle(tr("&File"));
  u.new_session->setText(tr("&New session…"));
  u.open_session->setText(tr("&Open session…"));
  u.save_session->setText(tr("&Save session"));
  u.save_as->setText(tr("Save session &as…"));
  u.record->setText(tr("&Record raw frames"));
  u.quit->setText(tr("&Quit"));
  u.source->setTitle(tr("&Source"));
  u.demo->setText(tr("&Demo"));
  u.camera->setText(tr("&Camera…"));
  u.sbs->setText(tr("&Stereo camera (side by side)…"));
  u.video->setText(tr("&Video file…"));
  u.folder->setText(tr("&Image folder…"));
  u.retry->setText(tr("&Retry source"));
  u.view->setTitle(tr("&View"));
  const QString layer_names[] = {
      tr("Hand area"),    tr("Centre and axes"), tr("Fingertips"),
      tr("Gaps"),         tr("Finger vectors"),  tr("Joints"),
      tr("Joint labels"), tr("Working area"),    tr("Rejection reasons")};
  for (std::size_t i = 0; i < u.layers.size(); ++i) u.layers[i].first->setText(layer_names[i]);
  u.zoom_in->setText(tr("Zoom &in"));
  u.zoom_out->setText(tr("Zoom &out"));
  u.zoom_fit->setText(tr("&Fit to window"));
  u.zoom_1->setText(tr("&Actual pixels"));
  u.patient->setText(tr("&Patient window"));
  u.patient_full->setText(tr("Patient window, &full screen"));
  u.mirror->setText(tr("&Mirror the patient view"));
  u.speech->setText(tr("&Spoken prompts"));
  u.scan->setTitle(tr("S&can"));
  u.capture_bg->setText(tr("Capture &empty table…"));
  u.clear_bg->setText(tr("&Forget empty table"));
  u.either->setText(tr("Either hand"));
  u.left->setText(tr("&Left hand"));
  u.right->setText(tr("&Right hand"));
  u.tools->setTitle(tr("&Tools"));
  u.settings->setText(tr("&Settings…"));
  u.evaluate->setText(tr("&Evaluate a labelled dataset…"));
  u.labelling->setText(tr("&Labelling tool…"));
  u.eval_dock->setWindowTitle(tr("Evaluation"));
  u.help->setTitle(tr("&Help"));
  u.shortcuts->setText(tr("&Keyboard shortcuts"));
  u.about->setText(tr("&About FingerJoint"));
  u.toolbar->setWindowTitle(tr("Main toolbar"));
  u.panel_dock->setWindowTitle(tr("Detection"));
  u.session_dock->setWindowTitle(tr("Session"));
}

void MainWindow::changeEvent(QEvent* e) {
  if (e->type() == QEvent::LanguageChange) {
    retranslate();
    refreshSessionList();
    ready_label_->setText(controller_.readyToScan() ? tr("READY TO SCAN") : tr("Not ready"));
  }
  QMainWindow::changeEvent(e);
}

void MainWindow::openLabelling() {
  // One labelling window, kept while the application runs (it guards its own unsaved work).
  if (!labelling_window_) {
    labelling_window_ = new LabellingWindow(this);
    labelling_window_->setWindowFlag(Qt::Window);
  }
  labelling_window_->show();
  labelling_window_->raise();
  labelling_window_->activateWindow();
}

void MainWindow::addModeDock(QDockWidget* dock, Qt::DockWidgetArea area) {
  addDockWidget(area, dock);
  view_menu_->addAction(dock->toggleViewAction());
}

void MainWindow::setLayer(bool Layers::*member, bool on) {
  Layers l = view_->layers();
  l.*member = on;
  view_->setLayers(l);
}

void MainWindow::onFrame(const QImage& image, const ProcessedFrame& frame) {
  view_->setFrame(image, frame.result);
  panel_->setDetection(frame.result, frame.stability);
  patient_->setFrame(image, frame.stability);
  rates_->setText(tr("camera %1 fps · detection %2 fps · dropped %3")
                      .arg(frame.camera_fps, 0, 'f', 1)
                      .arg(frame.detection_fps, 0, 'f', 1)
                      .arg(frame.dropped));
  const auto& t = frame.result.timing;
  times_->setText(tr("pre %1 · centre %2 · tips %3 · joints %4 · verify %5 · total %6 ms")
                      .arg(t.preprocessing_ms, 0, 'f', 1)
                      .arg(t.centre_rotation_ms, 0, 'f', 1)
                      .arg(t.tips_gaps_ms, 0, 'f', 1)
                      .arg(t.joints_ms, 0, 'f', 1)
                      .arg(t.verification_ms, 0, 'f', 1)
                      .arg(t.total_ms, 0, 'f', 1));
  if (source_label_->text().isEmpty() ||
      source_label_->text() != controller_.pipeline().sourceDescription())
    source_label_->setText(controller_.pipeline().sourceDescription());
}

void MainWindow::onStableSet(int index) {
  refreshSessionList();
  sets_->setCurrentRow(index);
  statusBar()->showMessage(tr("Stable joint set %1 recorded.").arg(index + 1), 5000);
}

void MainWindow::refreshSessionList() {
  const Session& s = controller_.session();
  sets_->clear();
  for (int i = 0; i < s.stable_sets.size(); ++i) {
    const auto& set = s.stable_sets[i];
    sets_->addItem(tr("%1  %2  %3 joints  (%4 hand)")
                       .arg(i + 1)
                       .arg(set.time.toLocalTime().toString(QStringLiteral("HH:mm:ss")))
                       .arg(set.joints.size())
                       .arg(set.hand == QLatin1String("left")    ? tr("left")
                            : set.hand == QLatin1String("right") ? tr("right")
                                                                 : tr("unknown")));
  }
  const QString code = s.patient_code.isEmpty() ? tr("(no patient code)") : s.patient_code;
  ui_->session_dock->setWindowTitle(tr("Session %1").arg(code));
}

void MainWindow::startDemo() {
  controller_.startSource(
      [] {
        return core::makeDemoSource({640, 480}, 15.0);
      },
      QStringLiteral("demo"));
  QSettings().setValue(keys::kLastSource, QStringLiteral("demo"));
}

void MainWindow::startCamera() {
  QSettings st;
  bool ok = false;
  const QString device = QInputDialog::getText(
      this, tr("Camera"), tr("Camera device (index such as 0, or a path such as /dev/video2):"),
      QLineEdit::Normal, st.value(keys::kLastCamera, QStringLiteral("0")).toString(), &ok);
  if (!ok || device.isEmpty()) return;
  core::CameraSettings cs;
  cs.device = device.toStdString();
  cs.width = st.value(keys::kCameraWidth, 1024).toInt();
  cs.height = st.value(keys::kCameraHeight, 768).toInt();
  cs.fps = st.value(keys::kCameraFps, 30.0).toDouble();
  st.setValue(keys::kLastCamera, device);
  st.setValue(keys::kLastSource, QStringLiteral("camera"));
  controller_.startSource([cs] { return core::makeCameraSource(cs); }, QStringLiteral("camera"));
}

void MainWindow::startSideBySideCamera() {
  bool ok = false;
  const QString device = QInputDialog::getText(
      this, tr("Stereo camera"), tr("Stereo camera device delivering both images side by side:"),
      QLineEdit::Normal, QStringLiteral("0"), &ok);
  if (!ok || device.isEmpty()) return;
  core::CameraSettings cs;
  cs.device = device.toStdString();
  controller_.startSource([cs] { return core::makeSideBySideSource(core::makeCameraSource(cs)); },
                          QStringLiteral("stereo"));
}

void MainWindow::startVideo() {
  QSettings st;
  const QString file =
      QFileDialog::getOpenFileName(this, tr("Open video"), st.value(keys::kLastVideo).toString(),
                                   tr("Videos (*.avi *.mp4 *.mkv *.mov);;All files (*)"));
  if (file.isEmpty()) return;
  st.setValue(keys::kLastVideo, file);
  controller_.startSource([file] { return core::makeVideoFileSource(file.toStdString(), true); },
                          QStringLiteral("video"));
}

void MainWindow::startFolder() {
  QSettings st;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Replay an image folder"),
                                                        st.value(keys::kLastFolder).toString());
  if (dir.isEmpty()) return;
  st.setValue(keys::kLastFolder, dir);
  startFolderPath(dir, st.value(keys::kFolderFps, 5.0).toDouble());
}

void MainWindow::startFolderPath(const QString& dir, double fps) {
  controller_.startSource(
      [dir, fps] { return core::makeImageFolderSource(dir.toStdString(), fps, true); },
      QStringLiteral("folder"));
}

void MainWindow::captureBackground() {
  BackgroundDialog dialog(controller_.pipeline(), 3, 15, this);
  dialog.exec();
  statusBar()->showMessage(dialog.resultMessage(), 8000);
}

void MainWindow::openSettings() {
  if (!settings_) {
    settings_ = new SettingsDialog(controller_.pipeline().detectorOptions(),
                                   controller_.pipeline().stabilityOptions(), this);
    settings_->setAttribute(Qt::WA_DeleteOnClose);
    connect(settings_, &SettingsDialog::detectorOptionsChanged, this,
            [this](const core::DetectorOptions& o) {
              controller_.pipeline().setDetectorOptions(o);
              QSettings().setValue(keys::kDetectorOptionsYaml, QString::fromStdString(o.toYaml()));
            });
    connect(settings_, &SettingsDialog::stabilityOptionsChanged, this,
            [this](const core::StabilityOptions& o) {
              controller_.pipeline().setStabilityOptions(o);
              patient_->setHoldTime(o.hold_time_s);
              QSettings st;
              st.setValue(keys::kStabilityTolerancePx, o.tolerance_px);
              st.setValue(keys::kStabilityToleranceMm, o.tolerance_mm);
              st.setValue(keys::kStabilityHoldS, o.hold_time_s);
              st.setValue(keys::kStabilityMinFrames, o.min_frames);
            });
    connect(settings_, &SettingsDialog::operatorLanguageChanged, this,
            [](const QString& code) { setApplicationLanguage(code); });
    connect(settings_, &SettingsDialog::patientLanguageChanged, patient_,
            &PatientWindow::setLanguage);
  }
  settings_->show();
  settings_->raise();
}

void MainWindow::newSession() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("New session"));
  auto* form = new QFormLayout(&dialog);
  auto* code = new QLineEdit(&dialog);
  code->setPlaceholderText(tr("anonymous code, e.g. P0042"));
  auto* left = new QCheckBox(tr("Left hand"), &dialog);
  auto* right = new QCheckBox(tr("Right hand"), &dialog);
  right->setChecked(true);
  form->addRow(tr("Patient code:"), code);
  form->addRow(tr("Hands to scan:"), left);
  form->addRow(QString(), right);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, [&] {
    if (!Session::validPatientCode(code->text()))
      QMessageBox::warning(&dialog, tr("New session"),
                           tr("Use an anonymous code of letters, digits, '-' and '_' (no names)."));
    else if (!left->isChecked() && !right->isChecked())
      QMessageBox::warning(&dialog, tr("New session"), tr("Choose at least one hand."));
    else
      dialog.accept();
  });
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted) return;
  QStringList hands;
  if (left->isChecked()) hands << QStringLiteral("left");
  if (right->isChecked()) hands << QStringLiteral("right");
  controller_.newSession(code->text(), hands);
  panel_->setExpectedHand(hands.size() == 1 ? std::optional(hands[0] == QLatin1String("left")
                                                                ? core::Handedness::Left
                                                                : core::Handedness::Right)
                                            : std::nullopt);
}

void MainWindow::openSession() {
  QSettings st;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Open session"),
                                                        st.value(keys::kLastSessionDir).toString());
  if (dir.isEmpty()) return;
  try {
    controller_.openSession(dir);
    st.setValue(keys::kLastSessionDir, dir);
  } catch (const SessionError& e) {
    QMessageBox::warning(
        this, tr("Open session"),
        tr("The session could not be opened:\n%1").arg(QString::fromStdString(e.what())));
  }
}

bool MainWindow::saveSession() {
  if (controller_.sessionFolder().isEmpty()) return saveSessionAs();
  try {
    controller_.saveSession(controller_.sessionFolder());
    statusBar()->showMessage(tr("Session saved to %1").arg(controller_.sessionFolder()), 5000);
    return true;
  } catch (const SessionError& e) {
    QMessageBox::warning(
        this, tr("Save session"),
        tr("The session could not be saved:\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool MainWindow::saveSessionAs() {
  if (controller_.session().patient_code.isEmpty()) {
    newSession();
    if (controller_.session().patient_code.isEmpty()) return false;
  }
  QSettings st;
  const QString dir = QFileDialog::getExistingDirectory(this, tr("Save session into folder"),
                                                        st.value(keys::kLastSessionDir).toString());
  if (dir.isEmpty()) return false;
  const QString folder =
      QDir(dir).filePath(controller_.session().patient_code + QLatin1Char('_') +
                         QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
  try {
    controller_.saveSession(folder);
    st.setValue(keys::kLastSessionDir, dir);
    statusBar()->showMessage(tr("Session saved to %1").arg(folder), 5000);
    return true;
  } catch (const SessionError& e) {
    QMessageBox::warning(
        this, tr("Save session"),
        tr("The session could not be saved:\n%1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

void MainWindow::showPatientWindow(bool full_screen) {
  QSettings st;
  patient_->showOnScreen(
      st.value(keys::kPatientScreen, QGuiApplication::screens().size() > 1 ? 1 : 0).toInt(),
      full_screen);
}

void MainWindow::restoreSettings() {
  QSettings st;
  if (!restoreGeometry(st.value(keys::kMainGeometry).toByteArray())) resize(1280, 820);
  restoreState(st.value(keys::kMainState).toByteArray());
  const QByteArray patient = st.value(keys::kPatientGeometry).toByteArray();
  if (!patient.isEmpty()) patient_->restoreGeometry(patient);
  ui_->mirror->setChecked(st.value(keys::kPatientMirror, true).toBool());
  ui_->speech->setChecked(st.value(keys::kSpeech, false).toBool());
  patient_->setLanguage(st.value(keys::kPatientLanguage).toString());
  const QStringList off = st.value(keys::kLayers).toStringList();
  for (std::size_t i = 0; i < ui_->layers.size(); ++i)
    if (off.contains(QString::number(i))) ui_->layers[i].first->setChecked(false);
}

void MainWindow::saveSettings() const {
  QSettings st;
  st.setValue(keys::kMainGeometry, saveGeometry());
  st.setValue(keys::kMainState, saveState());
  st.setValue(keys::kPatientGeometry, patient_->saveGeometry());
  st.setValue(keys::kPatientMirror, ui_->mirror->isChecked());
  st.setValue(keys::kSpeech, ui_->speech->isChecked());
  QStringList off;
  for (std::size_t i = 0; i < ui_->layers.size(); ++i)
    if (!ui_->layers[i].first->isChecked()) off << QString::number(i);
  st.setValue(keys::kLayers, off);
}

void MainWindow::applyStoredOptions() {
  QSettings st;
  const QString yaml = st.value(keys::kDetectorOptionsYaml).toString();
  if (!yaml.isEmpty()) {
    try {
      controller_.pipeline().setDetectorOptions(
          core::DetectorOptions::fromYaml(yaml.toStdString(), "settings"));
    } catch (const core::Error& e) {
      reportStartupProblem(tr("Detector settings"),
                           tr("Stored detector settings were invalid and were reset: %1")
                               .arg(QString::fromStdString(e.what())));
    }
  }
  core::StabilityOptions so = controller_.pipeline().stabilityOptions();
  so.tolerance_px = st.value(keys::kStabilityTolerancePx, so.tolerance_px).toDouble();
  so.tolerance_mm = st.value(keys::kStabilityToleranceMm, so.tolerance_mm).toDouble();
  so.hold_time_s = st.value(keys::kStabilityHoldS, so.hold_time_s).toDouble();
  so.min_frames = st.value(keys::kStabilityMinFrames, so.min_frames).toInt();
  try {
    controller_.pipeline().setStabilityOptions(so);
  } catch (const core::Error& e) {
    reportStartupProblem(tr("Stability settings"),
                         tr("Stored stability settings were invalid and were reset: %1")
                             .arg(QString::fromStdString(e.what())));
    controller_.pipeline().setStabilityOptions(core::StabilityOptions{});
  }
  patient_->setHoldTime(controller_.pipeline().stabilityOptions().hold_time_s);
}

void MainWindow::reportStartupProblem(const QString& title, const QString& text) {
  statusBar()->showMessage(text);
  QTimer::singleShot(0, this, [this, title, text] {
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
  });
}

void MainWindow::endWithoutQuestions() {
  saveSettings();
  controller_.stopSource();
  patient_->close();
}

void MainWindow::closeEvent(QCloseEvent* e) {
  saveSettings();
  const Session& s = controller_.session();
  if (!s.stable_sets.isEmpty() && controller_.sessionFolder().isEmpty()) {
    const auto answer = QMessageBox::question(
        this, tr("Quit"), tr("The session has recorded joint sets that are not saved. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel || (answer == QMessageBox::Save && !saveSession())) {
      e->ignore();
      return;
    }
  }
  controller_.stopSource();
  patient_->close();
  e->accept();
}

}  // namespace fj::ui
