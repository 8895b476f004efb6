// The 3D view rendered for real (Mesa's software OpenGL under Xvfb): the joints appear where the
// view projects them, in the colour of their state; footprints are drawn; the mouse turns the view.
#include <QApplication>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QtTest>
#include <numbers>

#include "../ui/strict_main.h"
#include "stereo/scan_target.h"
#include "view3d/view3d_legend.h"
#include "view3d/view3d_widget.h"

#include <vtkCamera.h>
#include <vtkRenderer.h>

using namespace fj;

namespace {

core::StereoCalibration rig() {
  const cv::Size size(1024, 768);
  const double f = 1.5 * size.width;
  const auto left = core::PinholeCamera::lookAt(size, f, f, 511.5, 383.5, {}, {-60.0, 0.0, 600.0},
                                                {-28.5, 0.0, 0.0}, {1.0, 0.0, 0.0});
  const auto right = core::PinholeCamera::lookAt(size, f, f, 511.5, 383.5, {}, {60.0, 0.0, 600.0},
                                                 {28.5, 0.0, 0.0}, {1.0, 0.0, 0.0});
  // The robot base beside the hand at table (85, 15, 0), turned by 90 degrees about z:
  // X_robot = R (X_table - origin).
  Eigen::Matrix4d robot;
  robot << 0, 1, 0, -15.0,  //
      -1, 0, 0, 85.0,       //
      0, 0, 1, 0.0,         //
      0, 0, 0, 1;
  return core::StereoCalibration::fromCameras(left, right, robot);
}

// A right hand lying along +y: every finger's joints usable, except the ring finger's PIP.
core::StereoResult hand(bool with_targets) {
  core::StereoResult r;
  r.status = core::StereoStatus::Triangulated;
  r.hand = core::Handedness::Right;
  const double finger_x[5] = {-70, -35, -8, 18, 42};
  const double along[4] = {95, 75, 55, 15};  // tip, DIP, PIP, MCP (y, mm)
  for (const core::JointId& id : core::stereoJointIds()) {
    core::StereoJoint j;
    j.finger = id.finger;
    j.kind = id.kind;
    const int f = static_cast<int>(id.finger), k = static_cast<int>(id.kind);
    j.table_mm = {finger_x[f], along[k] - (f == 0 ? 40.0 : 0.0), 9.0};
    j.triangulated = j.valid_left = j.valid_right = true;
    j.usable = !(id.finger == core::Finger::Ring && id.kind == core::JointKind::Pip);
    r.joints.push_back(j);
  }
  if (with_targets) {
    std::array<double, core::kFingerCount> radii;
    radii.fill(8.0);
    r.targets = core::computeTargets(r.joints, radii, Eigen::Matrix4d::Identity());
  }
  return r;
}

// The stability monitor's states for hand(): the thumb and index held long enough, the others
// still settling (the ring PIP is unusable, so unmeasured).
std::vector<core::JointStability> stability() {
  std::vector<core::JointStability> s;
  for (const core::JointId& id : core::stereoJointIds())
    s.push_back(id.finger == core::Finger::Ring && id.kind == core::JointKind::Pip
                    ? core::JointStability::Unmeasured
                : id.finger == core::Finger::Thumb || id.finger == core::Finger::Index
                    ? core::JointStability::Stable
                    : core::JointStability::Settling);
  return s;
}

QColor colourOf(const std::array<double, 3>& c) {
  return QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]),
                          static_cast<float>(c[2]));
}

bool near(const QColor& a, const QColor& b, int tolerance) {
  return std::abs(a.red() - b.red()) <= tolerance && std::abs(a.green() - b.green()) <= tolerance &&
         std::abs(a.blue() - b.blue()) <= tolerance;
}

QString text(const QColor& c) {
  return QString("(%1, %2, %3)").arg(c.red()).arg(c.green()).arg(c.blue());
}

}  // namespace

class View3dWidgetTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QVERIFY2(fj::ui::openGLAvailable(), "no OpenGL 3.2 (run under xvfb-run)"); }

  void aViewNeverShownIsDestroyedQuietly() {
    auto* view = new ui::View3dWidget;
    view->setCalibration(rig());
    view->setResult(hand(true));
    QVERIFY(!view->project({0, 0, 0}));  // no size yet
    delete view;
  }

  void jointsHaveTheirColourWhereTheyAreProjected() {
    ui::View3dWidget view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setCalibration(rig());
    view.setResult(hand(false), stability());
    QCOMPARE(view.scene().stableJointCount(), 7);  // thumb 3, index 4
    QCOMPARE(view.scene().settlingJointCount(), 11);
    QCOMPARE(view.scene().usableJointCount(), 18);
    QCOMPARE(view.scene().unusableJointCount(), 1);
    const QImage image = view.grabFramebuffer();
    QVERIFY(!image.isNull());
    const double dpr = view.devicePixelRatioF();

    const core::StereoResult r = hand(false);
    for (const core::StereoJoint& j : r.joints) {
      const auto p = view.project(j.table_mm);
      QVERIFY(p);
      QVERIFY(view.rect().contains(p->toPoint()));
      const QColor seen = image.pixelColor((p.value() * dpr).toPoint());
      const bool held = j.finger == core::Finger::Thumb || j.finger == core::Finger::Index;
      const QColor want = colourOf(!j.usable ? ui::Scene3dColours::kUnusableJoint
                                   : held    ? ui::Scene3dColours::kStableJoint
                                             : ui::Scene3dColours::kSettlingJoint);
      QVERIFY2(near(seen, want, 40), qPrintable(QString::fromStdString(j.name()) + ": " +
                                                text(seen) + " instead of " + text(want)));
      QCOMPARE(seen.alpha(), 255);  // opaque: Qt composites and grabs the alpha too
    }
    // Between the fingers the table shows, not a joint.
    const auto gap = view.project({-52, 55, 0});
    QVERIFY(gap);
    const QColor table = image.pixelColor((gap.value() * dpr).toPoint());
    QVERIFY2(near(table, colourOf(ui::Scene3dColours::kTable), 60), qPrintable(text(table)));
    for (const auto& c : {ui::Scene3dColours::kStableJoint, ui::Scene3dColours::kSettlingJoint,
                          ui::Scene3dColours::kUnusableJoint})
      QVERIFY(!near(table, colourOf(c), 60));

    // The hand becomes stable: every usable joint turns green at the next render.
    std::vector<core::JointStability> all_stable = stability();
    for (auto& s : all_stable)
      if (s == core::JointStability::Settling) s = core::JointStability::Stable;
    view.setResult(hand(false), all_stable);
    QCOMPARE(view.scene().stableJointCount(), 18);
    QTRY_VERIFY_WITH_TIMEOUT(
        near(
            view.grabFramebuffer().pixelColor(
                (*view.project(r.joint(core::Finger::Little, core::JointKind::Mcp)->table_mm) * dpr)
                    .toPoint()),
            colourOf(ui::Scene3dColours::kStableJoint), 40),
        2000);

    // Without stability (a frame the monitor did not compare) usable joints count as settling.
    view.setResult(hand(false));
    QCOMPARE(view.scene().stableJointCount(), 0);
    QCOMPARE(view.scene().settlingJointCount(), 18);

    if (const QByteArray out = qgetenv("FJ_VIEW3D_SNAPSHOT"); !out.isEmpty()) {
      view.setResult(hand(true), stability());
      view.setView(ui::Scene3d::View::Side);
      QVERIFY(view.saveSnapshot(QString::fromLocal8Bit(out)));
    }
  }

  void theRobotAxesFollowTheRobotBaseFrame() {
    ui::View3dWidget view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    core::StereoCalibration calibration = rig();
    view.setCalibration(calibration);
    const double dpr = view.devicePixelRatioF();
    const QColor x_axis = colourOf(ui::Scene3dColours::kRobotAxes[0]);
    // Halfway along the robot's x axis, in the table frame.
    const auto on_x_axis = [](const core::StereoCalibration& c) {
      const Eigen::Matrix4d robot_to_table = c.table_to_robot.inverse();
      return Eigen::Vector3d(robot_to_table.topLeftCorner<3, 3>() *
                                 Eigen::Vector3d(0.5 * ui::Scene3d::kRobotAxisMm, 0, 0) +
                             robot_to_table.topRightCorner<3, 1>());
    };
    const Eigen::Vector3d before = on_x_axis(calibration);
    QImage image = view.grabFramebuffer();
    QColor seen = image.pixelColor((*view.project(before) * dpr).toPoint());
    QVERIFY2(near(seen, x_axis, 40), qPrintable(text(seen)));

    // A new robot base frame (e.g. from the robot base frame dialog): the axes move, the user's
    // view does not.
    view.setView(ui::Scene3d::View::Side);
    double eye[3];
    view.scene().renderer()->GetActiveCamera()->GetPosition(eye);
    calibration.table_to_robot(0, 3) -= 60.0;  // the robot base 60 mm further along table +y
    view.setCalibration(calibration, false);
    double eye_after[3];
    view.scene().renderer()->GetActiveCamera()->GetPosition(eye_after);
    QCOMPARE(eye_after[0], eye[0]);
    QCOMPARE(eye_after[2], eye[2]);
    view.setView(ui::Scene3d::View::Top);
    const Eigen::Vector3d after = on_x_axis(calibration);
    QVERIFY((after - before).norm() > 50.0);
    image = view.grabFramebuffer();
    seen = image.pixelColor((*view.project(after) * dpr).toPoint());
    QVERIFY2(near(seen, x_axis, 40), qPrintable(text(seen)));
    seen = image.pixelColor((*view.project(before) * dpr).toPoint());
    QVERIFY2(!near(seen, x_axis, 60), qPrintable(text(seen)));
  }

  void theLegendCountsTheColours() {
    ui::Scene3d scene;
    scene.setResult(hand(false), stability());
    ui::View3dLegend legend;
    QVERIFY2(legend.text().contains("no hand triangulated"), qPrintable(legend.text()));
    core::StabilityUpdate update;
    update.state = core::GuidanceState::HoldingStill;
    update.progress = 0.4;
    legend.setState(scene, update);
    QVERIFY2(legend.text().contains("stable: 7") && legend.text().contains("settling: 11") &&
                 legend.text().contains("not usable: 1") && legend.text().contains("40 %"),
             qPrintable(legend.text()));
    // Each count follows a dot in its colour.
    const QColor stable = colourOf(ui::Scene3dColours::kStableJoint);
    QVERIFY2(legend.text().contains(stable.name()), qPrintable(legend.text()));
    update.state = core::GuidanceState::Stable;
    update.progress = 1.0;
    legend.setState(scene, update);
    QVERIFY2(legend.text().contains("scan targets ready"), qPrintable(legend.text()));
    QVERIFY(!legend.toolTip().isEmpty());
    legend.clearState();
    QVERIFY(legend.text().contains("no hand triangulated"));
  }

  void footprintsLieAlongTheFingers() {
    ui::View3dWidget view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setCalibration(rig());
    const core::StereoResult r = hand(true);
    view.setResult(r);
    QCOMPARE(view.scene().footprintCount(), r.usableTargetCount());
    QVERIFY(r.usableTargetCount() >= 10);
    const QImage image = view.grabFramebuffer();
    const double dpr = view.devicePixelRatioF();
    // The middle finger's PIP target: 20 mm from the joint along the finger, off the spheres but
    // inside the 58 mm footprint, the box shows its blue over the table.
    const core::ScanTarget* t = r.target(core::Finger::Middle, core::JointKind::Pip);
    QVERIFY(t && t->usable);
    const auto p = view.project(t->contact_table_mm + 20.0 * t->axis_table);
    QVERIFY(p);
    const QColor seen = image.pixelColor((p.value() * dpr).toPoint());
    QVERIFY2(seen.blue() > seen.red() + 30 && seen.blue() > seen.green() + 20,
             qPrintable(text(seen)));
    QCOMPARE(seen.alpha(), 255);  // the translucent box blends over the table, not the window
    QCOMPARE(image.pixelColor(2, 2).alpha(), 255);  // the background
    // The same through QWidget::grab (as window screenshots are taken), which composites the
    // framebuffer's alpha.
    const QImage grabbed = view.grab().toImage();
    const QColor composited = grabbed.pixelColor((p.value() * dpr).toPoint());
    QVERIFY2(near(composited, seen, 8), qPrintable(text(composited) + " vs " + text(seen)));
  }

  void mouseDragTurnsTheView() {
    ui::View3dWidget view;
    view.resize(640, 480);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setCalibration(rig());
    view.setResult(hand(false));
    view.grabFramebuffer();
    // The little finger's tip: far from the middle of the view, so that it moves on screen.
    const Eigen::Vector3d tip =
        hand(false).joint(core::Finger::Little, core::JointKind::Tip)->table_mm;
    const QPointF before = *view.project(tip);
    const auto direction = [&view] {
      double d[3];
      view.scene().renderer()->GetActiveCamera()->GetDirectionOfProjection(d);
      return Eigen::Vector3d(d[0], d[1], d[2]);
    };
    const Eigen::Vector3d looking = direction();

    const QPointF a(320, 240), b(400, 300);
    QMouseEvent press(QEvent::MouseButtonPress, a, view.mapToGlobal(a), Qt::LeftButton,
                      Qt::LeftButton, Qt::NoModifier);
    QMouseEvent move(QEvent::MouseMove, b, view.mapToGlobal(b), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QMouseEvent release(QEvent::MouseButtonRelease, b, view.mapToGlobal(b), Qt::LeftButton,
                        Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&view, &press);
    QApplication::sendEvent(&view, &move);
    QApplication::sendEvent(&view, &release);
    // The camera turned about the focal point (by 10 * 80 / 480 and 10 * 60 / 480 of 20 degrees).
    const double turned =
        std::acos(std::clamp(looking.dot(direction()), -1.0, 1.0)) * 180.0 / std::numbers::pi;
    QVERIFY2(turned > 20.0, qPrintable(QString::number(turned)));
    const QImage image = view.grabFramebuffer();
    const auto after = view.project(tip);
    QVERIFY(after);
    QVERIFY(*after != before);
    // Drawn where the turned camera projects it.
    const QColor seen = image.pixelColor((after.value() * view.devicePixelRatioF()).toPoint());
    QVERIFY2(near(seen, colourOf(ui::Scene3dColours::kSettlingJoint), 40), qPrintable(text(seen)));

    // The wheel zooms in: the tip moves away from the centre of the view.
    QWheelEvent wheel(QPointF(320, 240), view.mapToGlobal(QPointF(320, 240)), QPoint(),
                      QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    view.grabFramebuffer();
    const QPointF centre(320, 240);
    QVERIFY((*view.project(tip) - centre).manhattanLength() > (*after - centre).manhattanLength());
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat format;
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  qInstallMessageHandler(fj::test::strictHandler);
  QApplication app(argc, argv);
  View3dWidgetTest tc;
  const int failed = QTest::qExec(&tc, argc, argv);
  if (!fj::test::unexpectedMessages().isEmpty()) {
    std::fprintf(stderr, "FAIL: %lld unexpected warning(s), first: %s\n",
                 static_cast<long long>(fj::test::unexpectedMessages().size()),
                 qPrintable(fj::test::unexpectedMessages().first()));
    return failed + 1;
  }
  return failed;
}

#include "view3d_widget_test.moc"
