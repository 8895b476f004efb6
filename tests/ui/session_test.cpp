// Sessions are saved as a folder and reload unchanged; damaged files give a clear error.
#include <QtTest>

#include "strict_main.h"

#include <QTemporaryDir>

#include "detector/detector_options.h"
#include "session.h"

using namespace fj;

class SessionTest : public QObject {
  Q_OBJECT
 private slots:
  void saveAndReload() {
    QTemporaryDir dir;
    ui::Session s;
    s.patient_code = QStringLiteral("P0042");
    s.hands = {QStringLiteral("right")};
    s.camera = QStringLiteral("demo 640x480");
    s.detector_options_yaml = QString::fromStdString(core::DetectorOptions{}.toYaml());
    s.background = QImage(64, 48, QImage::Format_RGB888);
    s.background.fill(QColor(30, 30, 30));
    core::DetectionResult r;
    r.status = core::Status::Detected;
    r.hand = core::Handedness::Right;
    r.finger_width_px = 40.f;
    r.fingers[2].pip = {{10.5f, 20.25f}, 0.9f, true};
    r.fingers[2].mcp = {{11.f, 40.f}, 0.7f, true};
    QImage frame(64, 48, QImage::Format_RGB888);
    frame.fill(Qt::red);
    s.addStableSet(r, frame);
    s.save(dir.path());

    const ui::Session back = ui::Session::load(dir.path());
    QCOMPARE(back.patient_code, s.patient_code);
    QCOMPARE(back.hands, s.hands);
    QCOMPARE(back.background.size(), QSize(64, 48));
    QCOMPARE(back.stable_sets.size(), 1);
    const auto& set = back.stable_sets[0];
    QCOMPARE(set.hand, QStringLiteral("right"));
    QCOMPARE(set.joints.size(), 2);
    QCOMPARE(set.joints[0].finger, QStringLiteral("middle"));
    QCOMPARE(set.joints[0].joint, QStringLiteral("pip"));
    QCOMPARE(set.joints[0].x, 10.5);
    QCOMPARE(set.frame.pixelColor(0, 0), QColor(Qt::red));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("stable/001.png"))));
  }

  void damagedFilesAreRefused() {
    QTemporaryDir dir;
    QVERIFY_THROWS_EXCEPTION(ui::SessionError, ui::Session::load(dir.path()));
    QFile f(dir.filePath(QStringLiteral("session.json")));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{\"version\": 1, \"patient_code\": \"P1\", \"stable_sets\": [");
    f.close();
    try {
      ui::Session::load(dir.path());
      QFAIL("expected an error");
    } catch (const ui::SessionError& e) {
      QVERIFY(QString::fromStdString(e.what()).contains(QStringLiteral("session.json")));
    }
  }

  void patientCodesStayAnonymous() {
    QVERIFY(ui::Session::validPatientCode(QStringLiteral("P-001_a")));
    QVERIFY(!ui::Session::validPatientCode(QStringLiteral("Jane Doe")));
    QVERIFY(!ui::Session::validPatientCode(QString()));
  }
};

FJ_QTEST_MAIN(SessionTest)
#include "session_test.moc"
