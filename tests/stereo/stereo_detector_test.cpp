#include "stereo/stereo_detector.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <numbers>

#include "detector/errors.h"
#include "stability/stability_monitor.h"
#include "stereo/scan_target.h"
#include "stereo/stereo_json.h"
#include "test_scenes.h"

namespace fj::core {
namespace {

using Joints = std::array<Eigen::Vector3d, kStereoJointCount>;

struct Fixture {
  StereoCalibration rig = test::testRig({1024, 768});
  StereoDetector stereo{rig};
  Joints joints = test::handJoints(-10.0, -40.0, 1.45);
  // Detections as a perfect detector would report them in the rectified images.
  DetectionResult left() const { return test::detectionOf(joints, stereo.rectification().left); }
  DetectionResult right() const { return test::detectionOf(joints, stereo.rectification().right); }
};

Keypoint& joint(DetectionResult& r, Finger f, JointKind k) {
  return const_cast<Keypoint&>(r.fingers[idx(f)].joint(k));
}

TEST(StereoDetector, TriangulatesExactDetectionsInAllFrames) {
  Fixture fx;
  const StereoResult r = fx.stereo.triangulateDetections(fx.left(), fx.right(), true);
  EXPECT_EQ(r.status, StereoStatus::Triangulated);
  ASSERT_EQ(r.joints.size(), static_cast<std::size_t>(kStereoJointCount));
  EXPECT_EQ(r.usableJointCount(), kStereoJointCount);
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    const StereoJoint& j = r.joints[i];
    EXPECT_TRUE(j.usable) << j.name();
    // Detections are float px: exact to ~1e-5 px, so to ~1e-4 mm.
    EXPECT_LT((j.table_mm - fx.joints[i]).norm(), 1e-3) << j.name();
    EXPECT_LT((j.camera_mm - fx.rig.left.toCamera(fx.joints[i])).norm(), 1e-3);
    const Eigen::Vector3d robot = fx.rig.table_to_robot.topLeftCorner<3, 3>() * fx.joints[i] +
                                  fx.rig.table_to_robot.topRightCorner<3, 1>();
    EXPECT_LT((j.robot_mm - robot).norm(), 1e-3);
    EXPECT_LT(j.reprojection_left_px, 1e-3);
    EXPECT_LT(j.epipolar_px, 1e-3);
    // Raw px: where the raw cameras see the joint.
    EXPECT_LT((j.left_raw_px - *fx.rig.left.project(fx.joints[i])).norm(), 1e-3);
    EXPECT_LT((j.right_raw_px - *fx.rig.right.project(fx.joints[i])).norm(), 1e-3);
  }
  EXPECT_EQ(r.joints[0].name(), "thumb_tip");
  EXPECT_EQ(r.joints[1].name(), "thumb_ip");
  EXPECT_EQ(r.joints[3].name(), "index_tip");
  // The same through the raw cameras.
  const StereoResult raw = fx.stereo.triangulateDetections(
      test::detectionOf(fx.joints, fx.rig.left), test::detectionOf(fx.joints, fx.rig.right), false);
  for (std::size_t i = 0; i < raw.joints.size(); ++i)
    EXPECT_LT((raw.joints[i].table_mm - fx.joints[i]).norm(), 1e-3);
}

TEST(StereoDetector, ANewRobotFrameGivesWhatADetectorWithItGives) {
  Fixture fx;
  StereoCalibration moved = fx.rig;
  moved.table_to_robot.setIdentity();
  moved.table_to_robot.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitZ()).matrix();
  moved.table_to_robot.topRightCorner<3, 1>() = Eigen::Vector3d(-420.0, 35.0, -60.0);
  const StereoDetector with_moved{moved};
  const StereoResult want = with_moved.triangulateDetections(fx.left(), fx.right(), true);
  StereoResult r = fx.stereo.triangulateDetections(fx.left(), fx.right(), true);
  ASSERT_GT(r.usableTargetCount(), 0);
  ASSERT_GT((r.joints[5].robot_mm - want.joints[5].robot_mm).norm(), 10.0);
  setTableToRobot(r, moved.table_to_robot);
  ASSERT_EQ(r.joints.size(), want.joints.size());
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    EXPECT_LT((r.joints[i].robot_mm - want.joints[i].robot_mm).norm(), 1e-9) << r.joints[i].name();
    EXPECT_EQ(r.joints[i].table_mm, want.joints[i].table_mm);
  }
  ASSERT_EQ(r.targets.size(), want.targets.size());
  for (std::size_t i = 0; i < r.targets.size(); ++i)
    EXPECT_LT((r.targets[i].probe_to_robot - want.targets[i].probe_to_robot).cwiseAbs().maxCoeff(),
              1e-9)
        << r.targets[i].name();
}

TEST(StereoDetector, MarksJointsWithLargeErrorsUnusable) {
  Fixture fx;
  DetectionResult l = fx.left(), r = fx.right();
  joint(r, Finger::Index, JointKind::Pip).pos.y += 20.f;   // off its epipolar line
  joint(r, Finger::Middle, JointKind::Dip).pos.x -= 70.f;  // far too near: depth off
  const StereoResult s = fx.stereo.triangulateDetections(l, r, true);
  const StereoJoint& pip = *s.joint(Finger::Index, JointKind::Pip);
  EXPECT_TRUE(pip.triangulated);
  EXPECT_FALSE(pip.usable);
  EXPECT_NEAR(pip.epipolar_px, 20.0, 1e-3);
  EXPECT_NE(std::find(pip.issues.begin(), pip.issues.end(), JointIssue::Epipolar),
            pip.issues.end());
  EXPECT_GT(pip.reprojection_left_px, 4.0);
  const StereoJoint& dip = *s.joint(Finger::Middle, JointKind::Dip);
  EXPECT_FALSE(dip.usable);
  EXPECT_NE(std::find(dip.issues.begin(), dip.issues.end(), JointIssue::HeightImplausible),
            dip.issues.end());
  EXPECT_EQ(s.usableJointCount(), kStereoJointCount - 2);
  // Its target cannot be used, the others can.
  EXPECT_FALSE(s.target(Finger::Index, JointKind::Pip)->usable);
  EXPECT_TRUE(s.target(Finger::Ring, JointKind::Pip)->usable);
}

TEST(StereoDetector, DoesNotTriangulateUnmatchedDetections) {
  Fixture fx;
  DetectionResult l = fx.left(), r = fx.right();
  joint(r, Finger::Ring, JointKind::Dip).valid = false;
  joint(l, Finger::Little, JointKind::Tip).valid = false;
  const StereoResult s = fx.stereo.triangulateDetections(l, r, true);
  EXPECT_EQ(s.status, StereoStatus::Triangulated);
  const StereoJoint& dip = *s.joint(Finger::Ring, JointKind::Dip);
  EXPECT_TRUE(dip.valid_left);
  EXPECT_FALSE(dip.valid_right);
  EXPECT_FALSE(dip.triangulated);
  EXPECT_EQ(dip.issues, std::vector<JointIssue>{JointIssue::NotInRight});
  EXPECT_EQ(s.joint(Finger::Little, JointKind::Tip)->issues,
            std::vector<JointIssue>{JointIssue::NotInLeft});
  EXPECT_EQ(s.usableJointCount(), kStereoJointCount - 2);
  // One slot per joint; the two that are not usable are NaN.
  const JointSet js = s.jointSet();
  ASSERT_EQ(js.points.size(), static_cast<std::size_t>(kStereoJointCount));
  int unmeasured = 0;
  for (const cv::Point3f& p : js.points) unmeasured += std::isnan(p.x) ? 1 : 0;
  EXPECT_EQ(unmeasured, 2);
}

TEST(StereoDetector, AStillHandBecomesStableWhileWhichJointsAreUsableVaries) {
  // A still hand whose pairs lose a different joint each frame (as real pairs do): the hold goes
  // on over the joints the frames share, and each joint is averaged over the frames that had it.
  Fixture fx;
  StabilityOptions so;
  so.hold_time_s = 0.3;
  so.min_frames = 4;
  StabilityMonitor monitor(so);
  const std::array<std::pair<Finger, JointKind>, 4> lost = {{{Finger::Index, JointKind::Tip},
                                                             {Finger::Ring, JointKind::Dip},
                                                             {Finger::Little, JointKind::Mcp},
                                                             {Finger::Middle, JointKind::Pip}}};
  StabilityUpdate u;
  for (int i = 0; i < 4; ++i) {
    DetectionResult r = fx.right();
    joint(r, lost[static_cast<std::size_t>(i)].first, lost[static_cast<std::size_t>(i)].second)
        .valid = false;
    const StereoResult s = fx.stereo.triangulateDetections(fx.left(), r, true);
    EXPECT_EQ(s.usableJointCount(), kStereoJointCount - 1);
    const JointSet js = s.jointSet();
    u = monitor.update(s.guidanceResult(), 0.1 * i, &js);
  }
  EXPECT_EQ(u.state, GuidanceState::Stable);
  ASSERT_TRUE(u.became_stable);
  for (const cv::Point3f& p : u.stable_joints.points) EXPECT_TRUE(std::isfinite(p.x));
}

TEST(StereoDetector, ADetectionValidInOneImageOnlyIsMovement) {
  Fixture fx;
  DetectionResult r = fx.right();
  r.status = Status::Rejected;
  r.reasons = {Reason::FingersCross};
  const StereoResult s = fx.stereo.triangulateDetections(fx.left(), r, true);
  EXPECT_EQ(s.status, StereoStatus::SingleView);
  EXPECT_EQ(s.usableJointCount(), 0);
  for (const StereoJoint& j : s.joints) EXPECT_FALSE(j.triangulated);
  EXPECT_TRUE(s.jointSet().points.empty());
  EXPECT_TRUE(s.jointSet().three_d);
  EXPECT_EQ(s.guidanceResult().status, Status::Detected);

  // The stability monitor counts it as movement and restarts the hold.
  StabilityOptions so;
  so.hold_time_s = 0.2;
  so.min_frames = 3;
  StabilityMonitor monitor(so);
  const StereoResult good = fx.stereo.triangulateDetections(fx.left(), fx.right(), true);
  double t = 0.0;
  StabilityUpdate u;
  for (int i = 0; i < 5; ++i, t += 0.1) {
    const JointSet js = good.jointSet();
    u = monitor.update(good.guidanceResult(), t, &js);
  }
  EXPECT_EQ(u.state, GuidanceState::Stable);
  const JointSet none = s.jointSet();
  u = monitor.update(s.guidanceResult(), t, &none);
  EXPECT_EQ(u.state, GuidanceState::Moving);
  EXPECT_TRUE(u.lost_stable);

  // The right hand in one image and the left in the other: nothing is matched.
  DetectionResult other = fx.right();
  other.hand = Handedness::Left;
  EXPECT_EQ(fx.stereo.triangulateDetections(fx.left(), other, true).status, StereoStatus::Mismatch);
  DetectionResult none_l;
  EXPECT_EQ(fx.stereo.triangulateDetections(none_l, none_l, true).status, StereoStatus::NoHand);
}

TEST(StereoDetector, StabilityWorksInMillimetres) {
  Fixture fx;
  StabilityOptions so;
  so.hold_time_s = 0.3;
  so.min_frames = 3;
  so.tolerance_mm = 2.0;
  StabilityMonitor monitor(so);
  auto frame = [&](double dx_mm, double t) {
    Joints moved = fx.joints;
    for (auto& p : moved) p.x() += dx_mm;
    const StereoResult r = fx.stereo.triangulateDetections(
        test::detectionOf(moved, fx.stereo.rectification().left),
        test::detectionOf(moved, fx.stereo.rectification().right), true);
    const JointSet js = r.jointSet();
    return monitor.update(r.guidanceResult(), t, &js);
  };
  frame(0.0, 0.0);
  EXPECT_EQ(frame(1.0, 0.1).state, GuidanceState::HoldingStill);  // 1 mm: still
  EXPECT_EQ(frame(4.0, 0.2).state, GuidanceState::Moving);        // 4 mm: moved
  frame(4.0, 0.3);
  frame(4.5, 0.4);
  const StabilityUpdate u = frame(4.2, 0.6);
  EXPECT_EQ(u.state, GuidanceState::Stable);
  ASSERT_TRUE(u.became_stable);
  EXPECT_TRUE(u.stable_joints.three_d);
  ASSERT_EQ(u.stable_joints.points.size(), static_cast<std::size_t>(kStereoJointCount));
  // The averaged joints replace the frame's and give the targets.
  StereoResult r = fx.stereo.triangulateDetections(fx.left(), fx.right(), true);
  fx.stereo.applyStableJoints(r, u.stable_joints);
  EXPECT_NEAR(r.joints[5].table_mm.x(), fx.joints[5].x() + 4.175, 1e-3);
  EXPECT_NEAR(r.target(Finger::Index, JointKind::Pip)->joint_table_mm.x(),
              r.joint(Finger::Index, JointKind::Pip)->table_mm.x(), 1e-12);
}

TEST(ScanTargets, LayTheProbeAlongTheFingerOnTheSkin) {
  Fixture fx;
  const StereoResult r = fx.stereo.triangulateDetections(fx.left(), fx.right(), true);
  ASSERT_EQ(r.targets.size(), 14u);
  EXPECT_EQ(r.targets[0].name(), "thumb_ip");
  EXPECT_EQ(r.targets[1].name(), "thumb_mcp");
  EXPECT_EQ(r.targets[2].name(), "index_dip");
  EXPECT_EQ(r.usableTargetCount(), 14);
  for (const ScanTarget& t : r.targets) {
    const Eigen::Matrix3d R = t.probe_to_table.topLeftCorner<3, 3>();
    EXPECT_TRUE(isRotation(R, 1e-9)) << t.name();
    // x along the finger towards its tip, z into the finger (down), contact above the joint.
    const StereoJoint& tip = *r.joint(t.finger, JointKind::Tip);
    const Eigen::Vector3d to_tip = (tip.table_mm - t.joint_table_mm).normalized();
    EXPECT_GT(R.col(0).dot(to_tip), 0.95) << t.name();
    EXPECT_LT(R.col(2).z(), -0.95);
    EXPECT_NEAR(t.direction_table.z(), 0.0, 1e-12);
    EXPECT_NEAR(t.direction_table.norm(), 1.0, 1e-12);
    EXPECT_NEAR(t.normal_table.dot(t.axis_table), 0.0, 1e-9);
    EXPECT_NEAR(t.finger_radius_mm, 8.0, 0.5);  // 16 mm fingers
    EXPECT_NEAR((t.contact_table_mm - t.joint_table_mm).norm(), t.finger_radius_mm, 1e-9);
    EXPECT_GT(t.contact_table_mm.z(), t.joint_table_mm.z());
    EXPECT_LT((t.probe_to_robot - fx.rig.table_to_robot * t.probe_to_table).cwiseAbs().maxCoeff(),
              1e-9);
    // The 58 x 13 mm footprint around the contact point.
    const auto corners = probeFootprint(t);
    EXPECT_NEAR((corners[0] - corners[1]).norm(), 58.0, 1e-9);
    EXPECT_NEAR((corners[1] - corners[2]).norm(), 13.0, 1e-9);
  }
}

TEST(StereoJson, DocumentsJointsTargetsAndRobotMessages) {
  Fixture fx;
  DetectionResult r = fx.right();
  joint(r, Finger::Ring, JointKind::Dip).valid = false;
  const StereoResult s = fx.stereo.triangulateDetections(fx.left(), r, true);
  const nlohmann::ordered_json j = stereoResultToJson(s, "l.png", "r.png", fx.rig.table_to_robot);
  EXPECT_EQ(j["status"], "triangulated");
  EXPECT_EQ(j["joints"].size(), 19u);
  const auto& pip = j["joints"][5];
  EXPECT_EQ(pip["name"], "index_pip");
  for (const char* key : {"table_mm", "camera_mm", "robot_mm", "reprojection_error_px",
                          "epipolar_error_px", "usable", "left_px", "right_px", "issues"})
    EXPECT_TRUE(pip.contains(key)) << key;
  EXPECT_EQ(pip["table_mm"].size(), 3u);
  const auto& dip = j["joints"][12];
  EXPECT_EQ(dip["name"], "ring_dip");
  EXPECT_TRUE(dip["table_mm"].is_null());
  EXPECT_EQ(dip["issues"][0], "not_in_right");
  EXPECT_EQ(j["targets"].size(), 14u);
  EXPECT_EQ(j["targets"][0]["probe_to_robot"].size(), 4u);
  EXPECT_EQ(j["left_detection"]["status"], "detected");

  const std::string msg =
      robotTargetsMessage(s, fx.rig.table_to_robot, 7, 1765747800123, 42, TargetOptions{});
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  const auto m = nlohmann::json::parse(msg);
  EXPECT_EQ(m["type"], "targets");
  EXPECT_EQ(m["sequence"], 7);
  EXPECT_EQ(m["timestamp"], "2025-12-14T21:30:00.123Z");
  EXPECT_EQ(m["source_frame"], 42);
  EXPECT_EQ(m["frame_id"], "robot_base");
  EXPECT_EQ(m["targets"].size(), 14u);
  int usable = 0;
  for (const auto& t : m["targets"]) usable += t["usable"].get<bool>() ? 1 : 0;
  EXPECT_EQ(usable, s.usableTargetCount());
  EXPECT_EQ(m["usable_count"], s.usableTargetCount());
  EXPECT_GT(usable, 0);
  // ring_dip was not found in the right image: its target is there, marked unusable.
  for (const auto& t : m["targets"]) {
    if (t["name"] == "ring_dip") {
      EXPECT_FALSE(t["usable"].get<bool>());
    }
  }
  EXPECT_EQ(m["targets"][0]["probe_pose"].size(), 4u);
  // The pose's translation is the contact point in the robot frame.
  for (const auto& t : m["targets"])
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(t["probe_pose"][k][3].get<double>(), t["position"][k].get<double>(), 0.01);
  const auto hello = nlohmann::json::parse(robotHelloMessage());
  EXPECT_EQ(hello["protocol"], "fingerjoint-targets");
}

TEST(StereoDetector, ReportsBadFramesAndOptions) {
  Fixture fx;
  const StereoResult small =
      fx.stereo.detect(cv::Mat(100, 100, CV_8UC3, cv::Scalar(0)), cv::Mat(768, 1024, CV_8UC3));
  EXPECT_EQ(small.status, StereoStatus::Error);
  EXPECT_NE(small.left.error_message.find("calibration"), std::string::npos);
  EXPECT_EQ(small.joints.size(), static_cast<std::size_t>(kStereoJointCount));
  const StereoResult empty = fx.stereo.detect(cv::Mat(), cv::Mat());
  EXPECT_EQ(empty.status, StereoStatus::Error);

  StereoOptions o;
  o.max_epipolar_px = -1;
  EXPECT_THROW(fx.stereo.setOptions(o), Error);
  StereoCalibration bad = fx.rig;
  bad.R(0, 0) = 3.0;
  EXPECT_THROW(StereoDetector{bad}, Error);
}

}  // namespace
}  // namespace fj::core
