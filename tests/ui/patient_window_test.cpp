// The stability monitor drives the patient window through its states on a scripted stream.
#include <QtTest>

#include "strict_main.h"

#include "patient_window.h"
#include "stability/stability_monitor.h"

using namespace fj;

namespace {

core::DetectionResult hand(float dx, core::Status status = core::Status::Detected) {
  core::DetectionResult r;
  r.status = status;
  r.hand = core::Handedness::Right;
  for (int f = 0; f < core::kFingerCount; ++f) {
    auto& fr = r.fingers[f];
    const float x = 100.f + 30.f * static_cast<float>(f) + dx;
    fr.tip = {{x, 50.f}, 1.f, true};
    fr.pip = {{x, 100.f}, 1.f, true};
    fr.mcp = {{x, 150.f}, 1.f, true};
  }
  if (status == core::Status::Rejected) r.reasons = {core::Reason::TooFewFingertips};
  return r;
}

}  // namespace

class PatientWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void followsTheStates() {
    ui::PatientWindow w;
    w.resize(800, 600);
    w.setExpectedHand(core::Handedness::Right);
    w.setHoldTime(1.0);
    core::StabilityOptions o;
    o.hold_time_s = 1.0;
    o.min_frames = 3;
    o.expected_hand = core::Handedness::Right;
    core::StabilityMonitor m(o);
    QImage frame(320, 240, QImage::Format_RGB888);
    frame.fill(Qt::darkGray);

    core::DetectionResult none;
    none.status = core::Status::NoHand;
    w.setFrame(frame, m.update(none, 0.0));
    QVERIFY(w.state() == core::GuidanceState::NoHand);
    QCOMPARE(w.message(), QStringLiteral("Place your right hand inside the frame"));

    w.setFrame(frame, m.update(hand(0, core::Status::Rejected), 0.1));
    QVERIFY(w.state() == core::GuidanceState::NotAccepted);
    QCOMPARE(w.message(), QStringLiteral("Spread your fingers a little"));

    core::DetectionResult left = hand(0);
    left.hand = core::Handedness::Left;
    w.setFrame(frame, m.update(left, 0.2));
    QVERIFY(w.state() == core::GuidanceState::WrongHand);
    QCOMPARE(w.message(), QStringLiteral("Please use your right hand"));

    w.setFrame(frame, m.update(hand(0), 0.3));
    QVERIFY(w.state() == core::GuidanceState::HoldingStill);
    QVERIFY(w.message().startsWith(QStringLiteral("Hold still")));
    QVERIFY(w.message().contains(QStringLiteral("1 s")));
    for (int i = 4; i <= 14; ++i) w.setFrame(frame, m.update(hand(0.5f * (i % 2)), 0.1 * i));
    QVERIFY(w.state() == core::GuidanceState::Stable);
    QCOMPARE(w.message(), QStringLiteral("Thank you — keep your hand still while the scan runs"));
    QCOMPARE(w.progress(), 1.0);

    w.setFrame(frame, m.update(hand(25), 1.5));  // the hand moves: back to "hold still"
    QVERIFY(w.state() == core::GuidanceState::Moving);
    QCOMPARE(w.message(), QStringLiteral("Hold still"));

    const QImage shot = w.grab().toImage();
    QCOMPARE(shot.size(), QSize(800, 600));
  }

  void messagesWithoutExpectedHand() {
    core::StabilityUpdate u;
    u.state = core::GuidanceState::NoHand;
    QCOMPARE(ui::guidanceMessage(u, std::nullopt, 2.0),
             QStringLiteral("Place your hand inside the frame"));
    u.state = core::GuidanceState::HoldingStill;
    u.held_s = 0.2;
    QCOMPARE(ui::guidanceMessage(u, std::nullopt, 2.0), QStringLiteral("Hold still — 2 s"));
    u.state = core::GuidanceState::PartlyOutside;
    QCOMPARE(ui::guidanceMessage(u, std::nullopt, 2.0),
             QStringLiteral("Move your hand fully inside the frame"));
  }

  void refusedHandsAreToldWhatToChange() {
    // Too few fingertips: the fingers are closed. Fingers that cross, fan out (the thumb's too) or
    // look too short or long for the hand (a bent finger is foreshortened): straighten them.
    core::StabilityUpdate u;
    u.state = core::GuidanceState::NotAccepted;
    u.reasons = {core::Reason::TooFewFingertips};
    QCOMPARE(ui::guidanceMessage(u, std::nullopt, 2.0),
             QStringLiteral("Spread your fingers a little"));
    for (core::Reason r : {core::Reason::FingersCross, core::Reason::FingerSpreadImplausible,
                           core::Reason::FingerLengthImplausible}) {
      u.reasons = {core::Reason::JointOutsideHand, r};
      QCOMPARE(ui::guidanceMessage(u, std::nullopt, 2.0),
               QStringLiteral("Keep your fingers straight and a little apart"));
    }
  }
};

FJ_QTEST_MAIN(PatientWindowTest)
#include "patient_window_test.moc"
