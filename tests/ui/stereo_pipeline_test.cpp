// The live stereo path end to end: a replayed folder of generated stereo pairs (a still hand),
// a loaded stereo calibration, the stability monitor holding the hand in mm, the stable joint
// set's targets published to a real TCP client and exported to a file.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include "detector/image_io.h"
#include "robot/target_publisher.h"
#include "scan_controller.h"
#include "sources/frame_source.h"
#include "stereo_controller.h"
#include "strict_main.h"
#include "synth/stereo.h"

namespace {

QJsonObject readLine(QTcpSocket& socket, int timeout_ms) {
  QElapsedTimer timer;
  timer.start();
  // Spins the event loop: the server side lives in this thread.
  while (!socket.canReadLine()) {
    if (timer.elapsed() > timeout_ms) return {};
    QTest::qWait(10);
  }
  return QJsonDocument::fromJson(socket.readLine()).object();
}

}  // namespace

class StereoPipelineTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    fj::core::SynthOptions options;
    options.seed = 6;  // a hand the 2D detector accepts in both images
    options.image_size = {1024, 768};
    options.table = fj::core::TableChoice::Dark;
    const fj::core::StereoGenerator gen(options);
    QVERIFY(QDir(dir_.path()).mkpath("pairs/left"));
    QVERIFY(QDir(dir_.path()).mkpath("pairs/right"));
    for (int i = 0; i < 8; ++i) {
      const fj::core::StereoFrame f = gen.stillPair(i);
      const std::string name =
          QStringLiteral("%1.png").arg(i, 4, 10, QLatin1Char('0')).toStdString();
      fj::core::saveImage(dir_.filePath("pairs/left").toStdString() + "/" + name, f.left);
      fj::core::saveImage(dir_.filePath("pairs/right").toStdString() + "/" + name, f.right);
    }
    gen.calibration().save(dir_.filePath("calibration.yaml").toStdString());
    table_to_robot_ = gen.calibration().table_to_robot;
  }

  void badCalibrationFilesAreRefusedByName() {
    fj::ui::ScanController scan;
    fj::ui::StereoController stereo(scan.pipeline());
    const QString missing = dir_.filePath("nothing.yaml");
    const QString error = stereo.loadCalibration(missing);
    QVERIFY2(error.contains(missing), qPrintable(error));
    QFile bad(dir_.filePath("bad.yaml"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("%YAML:1.0\n---\ncalibration_format: \"something_else\"\n");
    bad.close();
    QVERIFY(!stereo.loadCalibration(bad.fileName()).isEmpty());
    QVERIFY(!stereo.calibration());
    QVERIFY(!scan.pipeline().stereoCalibration());
    QVERIFY(!stereo.exportTargets(dir_.filePath("t.json")).isEmpty());
  }

  void stableStereoSetIsPublishedAndExported() {
    fj::ui::ScanController scan;
    fj::ui::StereoController stereo(scan.pipeline());
    QCOMPARE(stereo.loadCalibration(dir_.filePath("calibration.yaml")), QString());
    QVERIFY(scan.pipeline().stereoCalibration());
    fj::core::StabilityOptions so;
    so.hold_time_s = 0.5;
    so.min_frames = 3;
    so.tolerance_mm = 3.0;
    scan.pipeline().setStabilityOptions(so);
    QVERIFY(!stereo.publishing());
    QVERIFY2(stereo.setPublishing(true, "127.0.0.1", 0), qPrintable(stereo.publishError()));
    QCOMPARE(stereo.publisher().address(), QHostAddress(QHostAddress::LocalHost));

    QTcpSocket robot;
    robot.connectToHost(QHostAddress::LocalHost, stereo.publisher().port());
    QTRY_COMPARE(robot.state(), QAbstractSocket::ConnectedState);
    QCOMPARE(readLine(robot, 5000).value("type").toString(), QString("hello"));

    int stereo_frames = 0;
    double largest_motion = 0.0;
    QMap<int, int> states;  // guidance state -> frames, for the failure message
    connect(&scan, &fj::ui::ScanController::frameReady, &stereo,
            [&](const QImage&, const fj::ui::ProcessedFrame& frame) {
              if (frame.stereo) {
                ++stereo_frames;
                ++states[static_cast<int>(frame.stability.state)];
                QCOMPARE(frame.right.size(), frame.image.size());
                if (frame.stability.state == fj::core::GuidanceState::HoldingStill)
                  largest_motion = std::max(largest_motion, frame.stability.motion);
              }
              stereo.onFrame(frame);
            });
    QSignalSpy stable(&stereo, &fj::ui::StereoController::stableTargets);
    const std::filesystem::path pairs = dir_.filePath("pairs").toStdString();
    scan.startSource([pairs] { return fj::core::makeImageFolderSource(pairs, 4.0, true); },
                     QStringLiteral("folder"));
    const bool became_stable = stable.wait(120000);
    QString seen;
    for (auto it = states.cbegin(); it != states.cend(); ++it)
      seen += QStringLiteral(" %1:%2").arg(it.key()).arg(it.value());
    QVERIFY2(became_stable, qPrintable(QStringLiteral("%1 stereo frames, states (frames)%2, largest "
                                                      "motion while holding %3 mm")
                                           .arg(stereo_frames)
                                           .arg(seen)
                                           .arg(largest_motion)));
    scan.stopSource();
    QVERIFY(stereo_frames >= 3);
    // Held still in mm: the generated hand only trembles (well below the 3 mm tolerance).
    QVERIFY2(largest_motion < 3.0, qPrintable(QString::number(largest_motion)));

    const auto result = stereo.lastStable();
    QVERIFY(result);
    QVERIFY(result->status == fj::core::StereoStatus::Triangulated);
    const int usable = stable.first().at(0).toInt();
    QCOMPARE(usable, result->usableTargetCount());
    // detect-stereo gives 8 to 10 usable targets on single pairs of this sequence (seed 6).
    QVERIFY2(usable >= 5, qPrintable(QString::number(usable)));
    QCOMPARE(stable.first().at(1).toULongLong(), quint64{1});

    const QJsonObject message = readLine(robot, 10000);
    QCOMPARE(message.value("type").toString(), QString("targets"));
    QCOMPARE(message.value("sequence").toInt(), 1);
    QCOMPARE(message.value("usable_count").toInt(), usable);
    // The published positions are the stable set's contact points in the robot frame.
    const QJsonArray targets = message.value("targets").toArray();
    QCOMPARE(targets.size(), static_cast<qsizetype>(result->targets.size()));
    for (int i = 0; i < targets.size(); ++i) {
      const fj::core::ScanTarget& t = result->targets[static_cast<std::size_t>(i)];
      const QJsonObject o = targets[i].toObject();
      QCOMPARE(o.value("name").toString(), QString::fromStdString(t.name()));
      QCOMPARE(o.value("usable").toBool(), t.usable);
      const Eigen::Vector3d robot_mm = table_to_robot_.topLeftCorner<3, 3>() * t.contact_table_mm +
                                       table_to_robot_.topRightCorner<3, 1>();
      const QJsonArray p = o.value("position").toArray();
      for (int k = 0; k < 3; ++k) QVERIFY(std::abs(p[k].toDouble() - robot_mm(k)) < 0.006);
    }

    const QString file = dir_.filePath("targets.json");
    QCOMPARE(stereo.exportTargets(file), QString());
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(doc.value("format").toString(), QString("fingerjoint_scan_targets"));
    QCOMPARE(doc.value("targets").toArray().size(), targets.size());
  }

 private:
  QTemporaryDir dir_;
  Eigen::Matrix4d table_to_robot_ = Eigen::Matrix4d::Identity();
};

FJ_QTEST_MAIN(StereoPipelineTest)
#include "stereo_pipeline_test.moc"
