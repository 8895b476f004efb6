// The robot base frame dialog driven as a user would (typing into the grid, OK, loading files),
// and the new transform applied through the stereo controller and the main window's stereo mode:
// saved into the calibration file, used by the pipeline and by the exported targets.
#include <Eigen/Geometry>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "geometry/stereo_calibration.h"
#include "main_window.h"
#include "robot_frame_dialog.h"
#include "scan_controller.h"
#include "settings_keys.h"
#include "stereo_controller.h"
#include "stereo_mode.h"
#include "strict_main.h"
#include "synth/stereo.h"

using namespace fj;

namespace {

Eigen::Matrix4d quarterTurn() {  // 90 degrees about z, then (-350.5, 120, 40) mm
  Eigen::Matrix4d T;
  T << 0, -1, 0, -350.5,  //
      1, 0, 0, 120,       //
      0, 0, 1, 40,        //
      0, 0, 0, 1;
  return T;
}

void type(QLineEdit* cell, const QString& text) {
  cell->selectAll();
  QTest::keyClick(cell, Qt::Key_Delete);
  QTest::keyClicks(cell, text);
}

void typeMatrix(ui::RobotFrameDialog& d, const Eigen::Matrix4d& T, int digits = 12) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) type(d.cell(r, c), QString::number(T(r, c), 'g', digits));
}

QPushButton* okButton(ui::RobotFrameDialog& d) {
  return d.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
}

void write(const QString& path, const QByteArray& content) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(content);
}

}  // namespace

class RobotFrameDialogTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    core::SynthOptions options;
    options.seed = 6;
    options.image_size = {640, 480};
    calibration_ = core::StereoGenerator(options).calibration();
  }

  void typedValuesAreValidatedAndApplied() {
    Eigen::Matrix4d applied = Eigen::Matrix4d::Zero();
    int calls = 0;
    ui::RobotFrameDialog d(Eigen::Matrix4d::Identity(), "/tmp/calib.yaml",
                           [&](const Eigen::Matrix4d& T) {
                             applied = T;
                             ++calls;
                             return QString();
                           });
    d.show();
    QVERIFY(okButton(d)->isEnabled());
    QVERIFY2(d.message().contains("no rotation"), qPrintable(d.message()));
    typeMatrix(d, quarterTurn());
    QVERIFY(d.transform());
    QCOMPARE(*d.transform(), quarterTurn());
    QVERIFY2(d.message().contains("90.0°"), qPrintable(d.message()));
    // The robot base origin in the table frame: -R^T t.
    const Eigen::Vector3d origin =
        -(quarterTurn().topLeftCorner<3, 3>().transpose() * quarterTurn().topRightCorner<3, 1>());
    QVERIFY2(d.message().contains(QString::number(origin.x(), 'f', 1)), qPrintable(d.message()));
    // A decimal comma is a decimal point.
    type(d.cell(2, 3), "40,25");
    QCOMPARE((*d.transform())(2, 3), 40.25);
    type(d.cell(2, 3), "40");
    QTest::mouseClick(okButton(d), Qt::LeftButton);
    QCOMPARE(calls, 1);
    QCOMPARE(applied, quarterTurn());
    QCOMPARE(d.result(), int(QDialog::Accepted));
  }

  void invalidInputSaysWhatIsWrongAndBlocksOk() {
    int calls = 0;
    ui::RobotFrameDialog d(quarterTurn(), "calib.yaml", [&](const Eigen::Matrix4d&) {
      ++calls;
      return QString();
    });
    d.show();
    type(d.cell(1, 2), "abc");
    QVERIFY(!d.transform());
    QVERIFY(!okButton(d)->isEnabled());
    QVERIFY2(d.message().contains("Row 2, column 3") && d.message().contains("abc"),
             qPrintable(d.message()));
    type(d.cell(1, 2), "");
    QVERIFY2(d.message().contains("Row 2, column 3 is empty"), qPrintable(d.message()));
    type(d.cell(1, 2), "0");
    QVERIFY(d.transform());

    type(d.cell(0, 1), "-2");  // a scaled column
    QVERIFY(!okButton(d)->isEnabled());
    QVERIFY2(d.message().contains("not orthonormal"), qPrintable(d.message()));
    QVERIFY(!d.useNearestRotation());  // too far from a rotation to be a rounding error
    QVERIFY2(d.message().contains("too far"), qPrintable(d.message()));
    type(d.cell(0, 1), "-1");
    type(d.cell(2, 2), "-1");  // a mirrored z axis
    QVERIFY2(d.message().contains("determinant -1"), qPrintable(d.message()));
    QVERIFY(!okButton(d)->isEnabled());
    d.accept();  // Return in a cell: refused the same way
    QCOMPARE(calls, 0);
    QVERIFY(d.isVisible());

    // A rotation printed with four digits: refused, and "Nearest rotation" corrects it.
    Eigen::Matrix4d turned = Eigen::Matrix4d::Identity();
    turned.topLeftCorner<3, 3>() =
        Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 2).normalized()).matrix();
    turned.topRightCorner<3, 1>() = Eigen::Vector3d(10, 20, 30);
    typeMatrix(d, turned, 4);
    QVERIFY(!d.transform());
    QVERIFY(d.useNearestRotation());
    QVERIFY(d.transform());
    QVERIFY(((*d.transform()) - turned).cwiseAbs().maxCoeff() < 1e-3);
    QVERIFY(okButton(d)->isEnabled());
  }

  void aFailedApplyKeepsTheDialogAndItsValues() {
    ui::RobotFrameDialog d(Eigen::Matrix4d::Identity(), "calib.yaml",
                           [](const Eigen::Matrix4d&) { return QStringLiteral("disk full"); });
    d.show();
    typeMatrix(d, quarterTurn());
    QTest::mouseClick(okButton(d), Qt::LeftButton);
    QVERIFY(d.isVisible());
    QVERIFY2(d.message().contains("disk full"), qPrintable(d.message()));
    QCOMPARE(*d.transform(), quarterTurn());
  }

  void loadsTransformFiles() {
    ui::RobotFrameDialog d(Eigen::Matrix4d::Identity(), "calib.yaml",
                           [](const Eigen::Matrix4d&) { return QString(); });
    const QString text = dir_.filePath("hand_eye.txt");
    write(text, "# hand-eye result\n0 -1 0 -350.5\n1 0 0 120\n0 0 1 40\n0 0 0 1\n");
    QCOMPARE(d.loadFile(text), QString());
    QCOMPARE(*d.transform(), quarterTurn());
    QCOMPARE(d.cell(0, 3)->text(), QStringLiteral("-350.5"));

    const QString yaml = dir_.filePath("calibration.yaml");
    calibration_.save(yaml.toStdString());
    QCOMPARE(d.loadFile(yaml), QString());
    QVERIFY(((*d.transform()) - calibration_.table_to_robot).cwiseAbs().maxCoeff() < 1e-9);

    const QString json = dir_.filePath("targets.json");
    write(json,
          "{\"format\": \"fingerjoint_scan_targets\", \"table_to_robot\": [[0, -1, 0, -350.5], "
          "[1, 0, 0, 120], [0, 0, 1, 40], [0, 0, 0, 1]]}\n");
    QCOMPARE(d.loadFile(json), QString());
    QCOMPARE(*d.transform(), quarterTurn());
  }

  void corruptFilesAreRefusedAndNothingIsLost() {
    ui::RobotFrameDialog d(quarterTurn(), "calib.yaml",
                           [](const Eigen::Matrix4d&) { return QString(); });
    type(d.cell(0, 3), "-351");  // an edit not yet applied
    const Eigen::Matrix4d before = *d.transform();
    const auto refused = [&](const QString& name, const QByteArray& content, const QString& why) {
      const QString path = dir_.filePath(name);
      write(path, content);
      const QString error = d.loadFile(path);
      QVERIFY2(error.contains(name) && error.contains(why), qPrintable(error));
      QCOMPARE(d.message(), error);
      QCOMPARE(*d.transform(), before);
    };
    refused("garbage.txt", "\x89PNG\r\n\x1a\n binary", "not a text file");
    refused("short.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n", "16 numbers");
    refused("broken.json", "{\"table_to_robot\": [[1, 0, 0, 0], [0, 1", "JSON");
    refused("scaled.txt", "2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", "orthonormal");
    refused("other.yaml", "%YAML:1.0\n---\nrotation: 3\n", "table_to_robot");
    const QString missing = dir_.filePath("missing.txt");
    QVERIFY(d.loadFile(missing).contains("missing.txt"));
    QCOMPARE(*d.transform(), before);
  }

  void theControllerSavesTheCalibrationAndUsesTheNewFrame() {
    QVERIFY(QDir(dir_.path()).mkpath("c"));
    const QString path = dir_.filePath("c/calibration.yaml");
    calibration_.save(path.toStdString());
    ui::ScanController scan;
    ui::StereoController stereo(scan.pipeline());
    QCOMPARE(stereo.loadCalibration(path), QString());
    QSignalSpy changed(&stereo, &ui::StereoController::tableToRobotChanged);
    QCOMPARE(stereo.setTableToRobot(quarterTurn()), QString());
    QCOMPARE(changed.count(), 1);
    QCOMPARE(stereo.calibration()->table_to_robot, quarterTurn());
    QCOMPARE(scan.pipeline().stereoCalibration()->table_to_robot, quarterTurn());
    // Saved: the file now holds the new frame and the rest unchanged.
    const core::StereoCalibration reread = core::StereoCalibration::load(path.toStdString());
    QCOMPARE(reread.table_to_robot, quarterTurn());
    QCOMPARE(reread.T, calibration_.T);

    Eigen::Matrix4d mirrored = quarterTurn();
    mirrored(2, 2) = -1.0;
    QVERIFY(stereo.setTableToRobot(mirrored).contains("table_to_robot"));
    QCOMPARE(stereo.calibration()->table_to_robot, quarterTurn());
    // A calibration file that can no longer be written: refused, nothing changed.
    QVERIFY(QDir(dir_.filePath("c")).removeRecursively());
    const QString error = stereo.setTableToRobot(Eigen::Matrix4d::Identity());
    QVERIFY2(error.contains("calibration.yaml"), qPrintable(error));
    QCOMPARE(stereo.calibration()->table_to_robot, quarterTurn());
    QCOMPARE(scan.pipeline().stereoCalibration()->table_to_robot, quarterTurn());
    QCOMPARE(changed.count(), 1);
  }

  void theMainWindowsActionOpensTheDialogOnTheLoadedCalibration() {
    QSettings().remove(ui::keys::kStereoCalibration);
    ui::MainWindow w;
    ui::StereoMode* mode = w.stereoMode();
    QVERIFY(mode);
    QVERIFY(!mode->robotFrameAction()->isEnabled());
    QVERIFY(mode->dock()->isHidden());  // no calibration: no 3D view
    QVERIFY(w.toolsMenu()->actions().contains(mode->robotFrameAction()));
    const QString path = dir_.filePath("window_calibration.yaml");
    calibration_.save(path.toStdString());
    mode->loadCalibrationFile(path);
    QVERIFY(mode->robotFrameAction()->isEnabled());
    QVERIFY(!mode->dock()->isHidden());  // a calibration brings the 3D view

    ui::RobotFrameDialog* d = mode->openRobotFrameDialog();
    QVERIFY(d);
    QVERIFY(((*d->transform()) - calibration_.table_to_robot).cwiseAbs().maxCoeff() < 1e-9);
    typeMatrix(*d, quarterTurn());
    QPointer<ui::RobotFrameDialog> alive(d);
    QTest::mouseClick(okButton(*d), Qt::LeftButton);
    QTRY_VERIFY(!alive);  // closed and deleted
    QCOMPARE(mode->controller().calibration()->table_to_robot, quarterTurn());
    QCOMPARE(core::StereoCalibration::load(path.toStdString()).table_to_robot, quarterTurn());
    QCOMPARE(QSettings().value(ui::keys::kStereoCalibration).toString(), path);
  }

 private:
  QTemporaryDir dir_;
  core::StereoCalibration calibration_;
};

FJ_QTEST_MAIN(RobotFrameDialogTest)
#include "robot_frame_dialog_test.moc"
