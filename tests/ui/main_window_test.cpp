// The main window with real sources: the demo's detections reach the view and the panels, layers
// toggle, the patient view follows, a failing camera gives a message and the application survives.
#include <QtTest>

#include "strict_main.h"

#include <QAction>
#include <QMenuBar>
#include <QStatusBar>
#include <QTemporaryDir>

#include <QDockWidget>
#include <QLabel>
#include <QSettings>
#include <QTableWidget>

#include "detection_panel.h"
#include "labelling/labelling_widget.h"
#include "labelling/labelling_window.h"
#include "main_window.h"
#include "patient_window.h"
#include "settings_keys.h"
#include "stereo_mode.h"

using namespace fj;

namespace {

QAction* findAction(QWidget* w, const QString& text) {
  for (QAction* a : w->findChildren<QAction*>())
    if (a->text().remove(QLatin1Char('&')) == text) return a;
  return nullptr;
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void demoDetectionsReachTheViews() {
    ui::MainWindow w;
    w.resize(1200, 800);
    w.show();
    w.startDemo();
    // The demo hand enters, settles and holds still: wait for a detection with joints.
    bool detected = false;
    QElapsedTimer timer;
    timer.start();
    while (!detected && timer.elapsed() < 60000) {
      QTest::qWait(100);
      detected = w.liveView()->result().status == core::Status::Detected &&
                 w.liveView()->result().hasJoints();
    }
    QVERIFY2(detected, "no detection from the demo within 60 s");
    QVERIFY(!w.liveView()->image().isNull());
    QVERIFY(w.controller().last().detection_fps > 0.0);

    // The joint table lists the 19 joints a hand has: no thumb DIP row shows.
    const auto* panel = w.findChild<ui::DetectionPanel*>();
    QVERIFY(panel);
    const auto* table = panel->findChild<QTableWidget*>();
    QVERIFY(table);
    int shown = 0;
    for (int r = 0; r < table->rowCount(); ++r) {
      if (table->isRowHidden(r)) continue;
      ++shown;
      QVERIFY2(!table->item(r, 0)->text().contains(QStringLiteral("DIP")) ||
                   !table->item(r, 0)->text().startsWith(QStringLiteral("Thumb")),
               qPrintable(table->item(r, 0)->text()));
    }
    QCOMPARE(shown, 19);
    QVERIFY(!table->item(2, 1)->text().isEmpty());  // the thumb's IP has its position

    // Layers toggle through their actions.
    QAction* joints = findAction(&w, QStringLiteral("Joints"));
    QVERIFY(joints);
    QVERIFY(w.liveView()->layers().joints);
    joints->trigger();
    QVERIFY(!w.liveView()->layers().joints);
    joints->trigger();
    QVERIFY(w.liveView()->layers().joints);

    // A screenshot of the window has content.
    const QImage shot = w.grab().toImage();
    QVERIFY(shot.width() >= 800);
    w.controller().stopSource();
  }

  void demoReachesStableAndRecordsTheJointSet() {
    ui::MainWindow w;
    w.show();
    QSignalSpy stable(&w.controller(), &ui::ScanController::stableSetRecorded);
    QSignalSpy ready(&w.controller(), &ui::ScanController::readyToScanChanged);
    w.startDemo();
    QVERIFY(stable.wait(90000));
    QVERIFY(w.patientWindow()->state() == core::GuidanceState::Stable);
    QVERIFY(w.controller().readyToScan());
    QCOMPARE(w.controller().session().stable_sets.size(), 1);
    QVERIFY(w.detectionPanel()->stateText().contains(QStringLiteral("Stable")));
    // The demo moves the hand after holding: readiness is withdrawn at once.
    QTRY_VERIFY_WITH_TIMEOUT(!w.controller().readyToScan(), 60000);
    w.controller().stopSource();
  }

  void failingCameraGivesAMessageAndTheAppSurvives() {
    ui::MainWindow w;
    w.show();
    QSignalSpy problems(&w.controller(), &ui::ScanController::sourceProblem);
    w.controller().setAutoRetry(200);
    w.controller().startSource(
        [] {
          return core::makeCameraSource({"/dev/video97", 0, 0, 0});
        },
        QStringLiteral("camera"));
    QVERIFY(problems.wait(5000));
    QVERIFY(problems.first().first().toString().contains(QStringLiteral("/dev/video97")));
    QVERIFY(problems.wait(5000));  // it retries on its own
    w.startDemo();                 // and the window still works with another source
    QTRY_VERIFY_WITH_TIMEOUT(!w.liveView()->image().isNull(), 20000);
    w.controller().stopSource();
  }

  void sessionSavedAndReloaded() {
    QTemporaryDir dir;
    ui::MainWindow w;
    w.controller().newSession(QStringLiteral("T01"), {QStringLiteral("left")});
    core::DetectionResult r;
    r.status = core::Status::Detected;
    r.hand = core::Handedness::Left;
    r.fingers[1].pip = {{5.f, 6.f}, 1.f, true};
    w.controller().session().addStableSet(r, QImage(8, 8, QImage::Format_RGB888));
    w.controller().saveSession(dir.filePath(QStringLiteral("s")));
    ui::MainWindow other;
    other.controller().openSession(dir.filePath(QStringLiteral("s")));
    QCOMPARE(other.controller().session().patient_code, QStringLiteral("T01"));
    QCOMPARE(other.controller().session().stable_sets.size(), 1);
  }

  void toolsMenuOpensOneLabellingWindow() {
    ui::MainWindow w;
    QAction* open = findAction(&w, QStringLiteral("Labelling tool…"));
    QVERIFY(open);
    QCOMPARE(open->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
    QVERIFY(!w.labellingWindow());
    open->trigger();
    ui::LabellingWindow* first = w.labellingWindow();
    QVERIFY(first);
    QVERIFY(first->isVisible());
    QVERIFY(first->isWindow());
    QVERIFY(first->labelling());
    first->hide();
    open->trigger();
    QCOMPARE(w.labellingWindow(), first);  // the same window, with its open dataset, comes back
    QVERIFY(first->isVisible());
  }

  void stereoCommandsAreInTheMenusAndTheRobotInterfaceIsOffUntilAsked() {
    QSettings().setValue(ui::keys::kRobotPort, 0);  // any free port: tests run side by side
    ui::MainWindow w;
    ui::StereoMode* stereo = w.stereoMode();
    QVERIFY(stereo);
    QVERIFY(w.sourceMenu()->actions().contains(stereo->loadCalibrationAction()));
    for (QAction* a : {stereo->wizardAction(), stereo->publishAction(), stereo->exportAction()})
      QVERIFY(w.toolsMenu()->actions().contains(a));
    QVERIFY(findAction(&w, QStringLiteral("Load stereo calibration…")));
    QVERIFY(findAction(&w, QStringLiteral("Publish targets to robot")));
    QCOMPARE(stereo->dock()->windowTitle(), QStringLiteral("3D view"));
    // The offscreen platform has no OpenGL: the dock says so instead of failing.
    QVERIFY(!stereo->view());
    const QLabel* note = stereo->dock()->findChild<QLabel*>();
    QVERIFY(note && note->text().contains(QStringLiteral("unavailable")));

    QVERIFY(!stereo->controller().publishing());
    QVERIFY(!stereo->exportAction()->isEnabled());
    stereo->publishAction()->trigger();
    QVERIFY(stereo->controller().publishing());
    QCOMPARE(stereo->controller().publisher().address(), QHostAddress(QHostAddress::LocalHost));
    QVERIFY(stereo->publishAction()->isChecked());
    stereo->publishAction()->trigger();
    QVERIFY(!stereo->controller().publishing());
    QCOMPARE(QSettings().value(ui::keys::kRobotPublish).toBool(), false);
    QSettings().remove(ui::keys::kRobotPort);
  }
};

FJ_QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
