// The robot interface through a real TCP connection on the loopback interface, and the targets
// export file.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include "robot/target_export.h"
#include "robot/target_publisher.h"
#include "strict_main.h"

using fj::core::Finger;
using fj::core::JointKind;

namespace {

// Two targets: index PIP (usable, lying along +x at 12 mm height) and middle PIP (unusable).
fj::core::StereoResult twoTargets() {
  fj::core::StereoResult r;
  r.status = fj::core::StereoStatus::Triangulated;
  r.hand = fj::core::Handedness::Right;
  fj::core::ScanTarget a;
  a.finger = Finger::Index;
  a.kind = JointKind::Pip;
  a.usable = true;
  a.joint_table_mm = {10, 20, 8};
  a.contact_table_mm = {10, 20, 16};
  a.normal_table = {0, 0, 1};
  a.probe_to_table.topLeftCorner<3, 3>() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  a.probe_to_table.topRightCorner<3, 1>() = a.contact_table_mm;
  fj::core::ScanTarget b = a;
  b.finger = Finger::Middle;
  b.usable = false;
  r.targets = {a, b};
  return r;
}

// A robot 100 mm to the side of the table origin, turned by 90 degrees about z.
Eigen::Matrix4d tableToRobot() {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  t.topRightCorner<3, 1>() << 100, 0, 0;
  return t;
}

// Spins the event loop (the server side lives in this thread) until a line arrives or 5 s pass.
QJsonObject readLine(QTcpSocket& socket) {
  QElapsedTimer timer;
  timer.start();
  while (!socket.canReadLine()) {
    if (timer.elapsed() > 5000) return {};
    QTest::qWait(5);
  }
  const QByteArray line = socket.readLine();
  if (!line.endsWith('\n')) return {};
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(line, &error);
  return error.error == QJsonParseError::NoError ? doc.object() : QJsonObject();
}

}  // namespace

class TargetPublisherTest : public QObject {
  Q_OBJECT
 private slots:
  void offUntilStartedAndLocalByDefault() {
    fj::ui::TargetPublisher publisher;
    QVERIFY(!publisher.isListening());
    QCOMPARE(publisher.publish(twoTargets(), tableToRobot(), 1), std::uint64_t{0});
    QVERIFY(publisher.start(QHostAddress(QHostAddress::LocalHost), 0));
    QCOMPARE(publisher.address(), QHostAddress(QHostAddress::LocalHost));
    QVERIFY(publisher.port() != 0);
  }

  void sendsHelloThenOneLinePerJointSet() {
    fj::ui::TargetPublisher publisher;
    QVERIFY2(publisher.start(QHostAddress(QHostAddress::LocalHost), 0),
             qPrintable(publisher.errorString()));
    QSignalSpy clients(&publisher, &fj::ui::TargetPublisher::clientsChanged);
    QTcpSocket a, b;
    a.connectToHost(QHostAddress::LocalHost, publisher.port());
    b.connectToHost(QHostAddress::LocalHost, publisher.port());
    QTRY_COMPARE(a.state(), QAbstractSocket::ConnectedState);
    QTRY_COMPARE(b.state(), QAbstractSocket::ConnectedState);
    QTRY_COMPARE(publisher.clientCount(), 2);

    const QJsonObject hello = readLine(a);
    QCOMPARE(hello.value("type").toString(), QString("hello"));
    QCOMPARE(hello.value("protocol").toString(), QString("fingerjoint-targets"));
    QCOMPARE(hello.value("frame_id").toString(), QString("robot_base"));
    QCOMPARE(readLine(b).value("type").toString(), QString("hello"));

    const QDateTime before = QDateTime::currentDateTimeUtc().addMSecs(-1);
    QCOMPARE(publisher.publish(twoTargets(), tableToRobot(), 41), std::uint64_t{1});
    QCOMPARE(publisher.publish(twoTargets(), tableToRobot(), 57), std::uint64_t{2});
    for (QTcpSocket* s : {&a, &b}) {
      const QJsonObject first = readLine(*s);
      const QJsonObject second = readLine(*s);
      QCOMPARE(first.value("type").toString(), QString("targets"));
      QCOMPARE(first.value("sequence").toInt(), 1);
      QCOMPARE(second.value("sequence").toInt(), 2);
      QCOMPARE(first.value("source_frame").toInt(), 41);
      QCOMPARE(second.value("source_frame").toInt(), 57);
      QCOMPARE(first.value("frame_id").toString(), QString("robot_base"));
      QCOMPARE(first.value("units").toString(), QString("mm"));
      QCOMPARE(first.value("hand").toString(), QString("right"));
      const QDateTime stamp =
          QDateTime::fromString(first.value("timestamp").toString(), Qt::ISODateWithMs);
      QVERIFY2(stamp.isValid(), qPrintable(first.value("timestamp").toString()));
      QVERIFY(stamp >= before && stamp <= QDateTime::currentDateTimeUtc());
      QCOMPARE(first.value("usable_count").toInt(), 1);

      const QJsonArray targets = first.value("targets").toArray();
      QCOMPARE(targets.size(), 2);
      const QJsonObject pip = targets[0].toObject();
      QCOMPARE(pip.value("name").toString(), QString("index_pip"));
      QVERIFY(pip.value("usable").toBool());
      QVERIFY(!targets[1].toObject().value("usable").toBool());
      // Table (10, 20, 16) in the robot frame: (100 - 20, 10, 16); x along the finger turns to +y.
      const QJsonArray position = pip.value("position").toArray();
      QCOMPARE(position[0].toDouble(), 80.0);
      QCOMPARE(position[1].toDouble(), 10.0);
      QCOMPARE(position[2].toDouble(), 16.0);
      const QJsonArray direction = pip.value("direction").toArray();
      QCOMPARE(direction[0].toDouble(), 0.0);
      QCOMPARE(direction[1].toDouble(), 1.0);
      const QJsonArray normal = pip.value("normal").toArray();
      QCOMPARE(normal[2].toDouble(), 1.0);
      const QJsonArray pose = pip.value("probe_pose").toArray();
      QCOMPARE(pose.size(), 4);
      QCOMPARE(pose[0].toArray()[3].toDouble(), 80.0);
      QCOMPARE(pose[1].toArray()[0].toDouble(), 1.0);   // probe x (along the finger) = robot y
      QCOMPARE(pose[2].toArray()[2].toDouble(), -1.0);  // probe z (the beam) points down
      QCOMPARE(pose[3].toArray()[3].toDouble(), 1.0);
    }

    // A client that leaves is forgotten; the others keep receiving.
    b.disconnectFromHost();
    QTRY_COMPARE(publisher.clientCount(), 1);
    QCOMPARE(publisher.publish(twoTargets(), tableToRobot(), 60), std::uint64_t{3});
    QCOMPARE(readLine(a).value("sequence").toInt(), 3);
    QVERIFY(clients.count() >= 3);

    publisher.stop();
    QVERIFY(!publisher.isListening());
    QTRY_COMPARE(a.state(), QAbstractSocket::UnconnectedState);
  }

  void reportsATakenPortAndABadAddress() {
    fj::ui::TargetPublisher first, second;
    QVERIFY(first.start(QHostAddress(QHostAddress::LocalHost), 0));
    QVERIFY(!second.start(QHostAddress(QHostAddress::LocalHost), first.port()));
    QVERIFY2(second.errorString().contains(QString::number(first.port())),
             qPrintable(second.errorString()));
    QVERIFY(!second.start(QHostAddress(QString("not-an-address")), 0));
    QVERIFY(second.errorString().contains("address"));
    QVERIFY(!second.isListening());
  }

  void exportsTargetsAtomically() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = dir.filePath("targets.json");
    QCOMPARE(fj::ui::exportTargets(path, twoTargets(), tableToRobot()), QString());
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(file.readAll()).object();
    QCOMPARE(doc.value("format").toString(), QString("fingerjoint_scan_targets"));
    QCOMPARE(doc.value("frame").toString(), QString("robot_base"));
    const QJsonArray targets = doc.value("targets").toArray();
    QCOMPARE(targets.size(), 2);
    QCOMPARE(targets[0].toObject().value("name").toString(), QString("index_pip"));
    QCOMPARE(dir.path(), QFileInfo(path).absolutePath());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{"targets.json"});  // no temp

    const QString bad = dir.filePath("missing/folder/targets.json");
    const QString error = fj::ui::exportTargets(bad, twoTargets(), tableToRobot());
    QVERIFY2(error.contains(bad), qPrintable(error));
    QVERIFY(!fj::ui::exportTargets(path, fj::core::StereoResult{}, tableToRobot()).isEmpty());
  }
};

FJ_QTEST_MAIN(TargetPublisherTest)
#include "target_publisher_test.moc"
