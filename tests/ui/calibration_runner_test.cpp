// The stereo calibration wizard's runner and dialog on generated board pairs: progress and the
// outcome arrive as signals, bad inputs are refused with a sentence naming them, the calibration
// is saved and can be loaded back.
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "calibration_runner.h"
#include "detector/image_io.h"
#include "stereo_calibration_dialog.h"
#include "strict_main.h"
#include "synth/stereo.h"

class CalibrationRunnerTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    fj::core::SynthOptions options;
    options.seed = 21;
    const fj::core::StereoGenerator gen(options);
    for (int i = 0; i < 8; ++i) {
      const fj::core::BoardView v = gen.board(i);
      const QString n = QStringLiteral("%1.png").arg(i + 1, 2, 10, QLatin1Char('0'));
      fj::core::saveImage(dir_.filePath("left_" + n).toStdString(), v.left);
      fj::core::saveImage(dir_.filePath("right_" + n).toStdString(), v.right);
    }
    baseline_mm_ = gen.calibration().baselineMm();
  }

  void refusesBadInputsByName() {
    fj::ui::CalibrationRunner runner;
    const QString board_error = runner.start(dir_.path(), "chessboard:9by6", {});
    QVERIFY2(board_error.contains("9by6"), qPrintable(board_error));
    const QString missing = dir_.filePath("nowhere");
    const QString folder_error = runner.start(missing, "chessboard:9x6:25mm", {});
    QVERIFY2(folder_error.contains(missing), qPrintable(folder_error));
    QVERIFY(!runner.running());
  }

  void calibratesWithProgressAndSaves() {
    fj::ui::StereoCalibrationDialog dialog;
    QSignalSpy progress(&dialog.runner(), &fj::ui::CalibrationRunner::progress);
    QSignalSpy finished(&dialog.runner(), &fj::ui::CalibrationRunner::finished);
    QSignalSpy saved(&dialog, &fj::ui::StereoCalibrationDialog::calibrationSaved);
    dialog.setPairsFolder(dir_.path());
    dialog.setBoard("chessboard:9x6:25mm");
    dialog.run();
    QVERIFY(dialog.runner().running());
    QVERIFY(finished.wait(120000));
    QVERIFY2(finished.first().at(0).toBool(), qPrintable(finished.first().at(1).toString()));
    QVERIFY(progress.count() >= 8);
    const auto& report = dialog.runner().report();
    QVERIFY(report);
    QCOMPARE(report->used_pairs, 8);
    QVERIFY(std::abs(report->calibration.baselineMm() / baseline_mm_ - 1.0) < 0.005);
    QVERIFY(dialog.reportText().contains("RMS reprojection error"));
    QVERIFY(dialog.reportText().contains(QString::number(report->rms_stereo_px, 'f', 3)));

    const QString path = dir_.filePath("out/calibration.yaml");
    QVERIFY(QDir().mkpath(dir_.filePath("out")));
    QCOMPARE(dialog.saveTo(path), QString());
    QCOMPARE(saved.count(), 1);
    const auto loaded = fj::core::StereoCalibration::load(path.toStdString());
    QVERIFY(std::abs(loaded.baselineMm() - report->calibration.baselineMm()) < 1e-6);
    QVERIFY(!dialog.saveTo(dir_.filePath("missing/folder/c.yaml")).isEmpty());
  }

 private:
  QTemporaryDir dir_;
  double baseline_mm_ = 0.0;
};

FJ_QTEST_MAIN(CalibrationRunnerTest)
#include "calibration_runner_test.moc"
