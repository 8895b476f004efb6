#include "geometry/stereo_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include <unistd.h>
#include <filesystem>
#include <functional>
#include <limits>
#include <sstream>

#include "detector/errors.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

StereoCalibration sampleCalibration() {
  const cv::Size size(1024, 768);
  PlumbBob dl{-0.08, 0.06, 0.0004, -0.0003, -0.01}, dr{-0.07, 0.05, -0.0002, 0.0005, -0.02};
  const PinholeCamera left = PinholeCamera::lookAt(size, 1536.2, 1537.1, 514.3, 381.9, dl,
                                                   {-60, 0, 600}, {-28.5, 0, 0}, {1, 0.001, 0});
  const PinholeCamera right = PinholeCamera::lookAt(size, 1531.7, 1532.4, 509.1, 385.2, dr,
                                                    {60, 0.3, 601}, {28.5, 0, 0}, {1, -0.003, 0});
  Eigen::Matrix4d robot = Eigen::Matrix4d::Identity();
  robot.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.1, 0.2, 1).normalized()).toRotationMatrix();
  robot.topRightCorner<3, 1>() = Eigen::Vector3d(-350, 20, -45);
  StereoCalibration c = StereoCalibration::fromCameras(left, right, robot);
  c.rms_left_px = 0.21;
  c.rms_stereo_px = 0.34;
  return c;
}

// The YAML of `c` with the block of `key` (its line and the indented lines below it) replaced.
std::string replaceKey(const std::string& yaml, const std::string& key, const std::string& block) {
  std::istringstream in(yaml);
  std::string line, out;
  bool skipping = false, done = false;
  while (std::getline(in, line)) {
    if (skipping && !line.empty() && line[0] == ' ') continue;
    skipping = false;
    if (!done && line.rfind(key + ":", 0) == 0) {
      skipping = true;
      done = true;
      out += block;
      continue;
    }
    out += line + "\n";
  }
  EXPECT_TRUE(done) << key;
  return out;
}

void expectInvalid(const std::string& yaml, const std::string& key) {
  try {
    StereoCalibration::fromYaml(yaml, "calib.yaml");
    ADD_FAILURE() << "no error for " << key;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration) << e.what();
    EXPECT_EQ(e.subject(), "calib.yaml");
    EXPECT_NE(std::string(e.what()).find("'" + key + "'"), std::string::npos)
        << "message does not name " << key << ": " << e.what();
  }
}

TEST(StereoCalibration, YamlRoundTripKeepsEveryValue) {
  const StereoCalibration c = sampleCalibration();
  const std::string yaml = c.toYaml();
  EXPECT_EQ(yaml.rfind("%YAML:1.0", 0), 0u);
  const StereoCalibration b = StereoCalibration::fromYaml(yaml, "memory");
  for (const auto& [x, y] : {std::pair{&c.left, &b.left}, std::pair{&c.right, &b.right}}) {
    EXPECT_EQ(x->image_size, y->image_size);
    EXPECT_DOUBLE_EQ(x->fx, y->fx);
    EXPECT_DOUBLE_EQ(x->fy, y->fy);
    EXPECT_DOUBLE_EQ(x->cx, y->cx);
    EXPECT_DOUBLE_EQ(x->cy, y->cy);
    EXPECT_DOUBLE_EQ(x->distortion.k1, y->distortion.k1);
    EXPECT_DOUBLE_EQ(x->distortion.p2, y->distortion.p2);
    EXPECT_DOUBLE_EQ(x->distortion.k3, y->distortion.k3);
    EXPECT_LT((x->R - y->R).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((x->t - y->t).cwiseAbs().maxCoeff(), 1e-11);
  }
  EXPECT_LT((c.R - b.R).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((c.T - b.T).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((c.table_to_left - b.table_to_left).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((c.table_to_robot - b.table_to_robot).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(b.rms_left_px, c.rms_left_px);
  EXPECT_FALSE(b.rms_right_px);
  EXPECT_EQ(b.rms_stereo_px, c.rms_stereo_px);
  EXPECT_NEAR(b.baselineMm(), 120.0, 1.0);
}

TEST(StereoCalibration, FileRoundTripIsAtomicAndValidated) {
  const fs::path dir = fs::temp_directory_path() / ("fj_calib_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const StereoCalibration c = sampleCalibration();
  c.save(dir / "calibration.yaml");
  const StereoCalibration b = StereoCalibration::load(dir / "calibration.yaml");
  EXPECT_LT((c.right.t - b.right.t).norm(), 1e-9);
  // No temporary file is left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
  EXPECT_THROW(StereoCalibration::load(dir / "missing.yaml"), Error);
  fs::remove_all(dir);
}

TEST(StereoCalibration, DerivedPosesAreConsistent) {
  const StereoCalibration c = sampleCalibration();
  // X_right = R X_left + T for any table point.
  const Eigen::Vector3d p(12.0, -40.0, 15.0);
  const Eigen::Vector3d l = c.left.toCamera(p), r = c.right.toCamera(p);
  EXPECT_LT((c.R * l + c.T - r).norm(), 1e-9);
  StereoCalibration d = c;
  d.right.R.setIdentity();
  d.updateCameraPoses();
  EXPECT_LT((d.right.R - c.right.R).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(StereoCalibration, EveryBadValueNamesItsKey) {
  const StereoCalibration good = sampleCalibration();
  auto with = [&](const std::function<void(StereoCalibration&)>& change) {
    StereoCalibration c = good;
    change(c);
    return c.toYaml();
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expectInvalid(with([](auto& c) { c.left.fx = -1500.0; }), "left_camera_matrix");
  expectInvalid(with([](auto& c) { c.right.fy = 0.0; }), "right_camera_matrix");
  expectInvalid(with([](auto& c) { c.left.cx = 2000.0; }), "left_camera_matrix");
  expectInvalid(with([](auto& c) { c.right.cy = -30.0; }), "right_camera_matrix");
  expectInvalid(with([&](auto& c) { c.left.distortion.k2 = nan; }), "left_distortion_coefficients");
  expectInvalid(with([](auto& c) {
                  c.right.image_size = {640, 480};
                  c.right.cx = 320;
                  c.right.cy = 240;
                }),
                "right_image_width");
  expectInvalid(with([](auto& c) { c.left.image_size.height = -5; }), "left_image_height");
  expectInvalid(with([](auto& c) { c.R(0, 1) += 0.05; }), "R");
  expectInvalid(with([](auto& c) { c.R = -c.R; }), "R");  // a reflection
  expectInvalid(with([&](auto& c) { c.T(2) = nan; }), "T");
  expectInvalid(with([](auto& c) { c.T.setZero(); }), "T");
  expectInvalid(with([](auto& c) { c.table_to_left(0, 0) = 1.3; }), "table_to_left");
  expectInvalid(with([](auto& c) { c.table_to_left(3, 1) = 0.2; }), "table_to_left");
  expectInvalid(with([](auto& c) { c.table_to_robot(1, 1) = 0.5; }), "table_to_robot");
  expectInvalid(with([&](auto& c) { c.table_to_robot(0, 3) = nan; }), "table_to_robot");
  expectInvalid(with([](auto& c) { c.rms_left_px = -1.0; }), "rms_left_px");

  const std::string yaml = good.toYaml();
  for (const char* key :
       {"calibration_format", "format_version", "left_image_width", "right_image_height",
        "left_camera_matrix", "right_distortion_model", "left_distortion_coefficients", "R", "T",
        "table_to_left", "table_to_robot"})
    expectInvalid(replaceKey(yaml, key, ""), key);
  // Wrong sizes and types.
  expectInvalid(replaceKey(yaml, "left_camera_matrix",
                           "left_camera_matrix: !!opencv-matrix\n   rows: 2\n   cols: 3\n   dt: d\n"
                           "   data: [ 1., 0., 2., 0., 1., 3. ]\n"),
                "left_camera_matrix");
  expectInvalid(
      replaceKey(yaml, "right_distortion_coefficients",
                 "right_distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 4\n"
                 "   dt: d\n   data: [ 0., 0., 0., 0. ]\n"),
      "right_distortion_coefficients");
  expectInvalid(replaceKey(yaml, "T", "T: [ 1, 2, 3 ]\n"), "T");
  expectInvalid(replaceKey(yaml, "table_to_left",
                           "table_to_left: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n"
                           "   data: [ 1., 0., 0., 0., 0., 1., 0., 0., 0., 0., 1., 0. ]\n"),
                "table_to_left");
  expectInvalid(replaceKey(yaml, "left_image_width", "left_image_width: wide\n"),
                "left_image_width");
  expectInvalid(replaceKey(yaml, "left_distortion_model", "left_distortion_model: fisheye\n"),
                "left_distortion_model");
  expectInvalid(replaceKey(yaml, "calibration_format", "calibration_format: something_else\n"),
                "calibration_format");
  expectInvalid(replaceKey(yaml, "format_version", "format_version: 99\n"), "format_version");
  expectInvalid(replaceKey(yaml, "left_camera_matrix",
                           "left_camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n"
                           "   data: [ 1500., 3., 512., 0., 1500., 384., 0., 0., 1. ]\n"),
                "left_camera_matrix");  // skew
}

TEST(StereoCalibration, TextThatIsNoCalibrationIsRefused) {
  for (const char* text : {"", "   \n", "{{{{ not yaml", "%YAML:1.0\n---\nfoo: 1\n"}) {
    try {
      StereoCalibration::fromYaml(text, "x.yaml");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration);
      EXPECT_EQ(e.subject(), "x.yaml");
    }
  }
}

TEST(RigidTransform, IssueNamesTheFirstProblem) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  T.topRightCorner<3, 1>() = Eigen::Vector3d(-350.0, 120.5, 40.0);
  EXPECT_TRUE(rigidTransformIssue(T).ok());
  EXPECT_NO_THROW(checkRigidTransform(T, "s", "k"));

  Eigen::Matrix4d bad = T;
  bad(1, 2) = std::numeric_limits<double>::quiet_NaN();
  RigidTransformIssue issue = rigidTransformIssue(bad);
  EXPECT_EQ(issue.kind, RigidTransformIssue::Kind::NonFinite);
  EXPECT_EQ(issue.row, 1);
  EXPECT_EQ(issue.col, 2);

  bad = T;
  bad(3, 1) = 0.5;
  issue = rigidTransformIssue(bad);
  EXPECT_EQ(issue.kind, RigidTransformIssue::Kind::BottomRow);
  EXPECT_EQ(issue.col, 1);

  bad = T;
  bad(0, 0) += 1e-3;
  issue = rigidTransformIssue(bad);
  EXPECT_EQ(issue.kind, RigidTransformIssue::Kind::NotOrthonormal);
  EXPECT_GT(issue.value, 1e-4);

  bad = T;
  bad.row(2).head<3>() *= -1.0;  // a mirrored axis
  issue = rigidTransformIssue(bad);
  EXPECT_EQ(issue.kind, RigidTransformIssue::Kind::Reflection);
  EXPECT_NEAR(issue.value, -1.0, 1e-9);
  try {
    checkRigidTransform(bad, "robot.txt", "table_to_robot");
    ADD_FAILURE() << "a reflection was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("table_to_robot"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reflection"), std::string::npos) << e.what();
  }
}

TEST(RigidTransform, NearestRemovesRoundingButNotMistakes) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(2.1, Eigen::Vector3d(0.3, -1, 0.2).normalized()).matrix();
  T.topRightCorner<3, 1>() = Eigen::Vector3d(10.0, -20.0, 30.0);
  Eigen::Matrix4d rounded = T;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rounded(r, c) = std::round(T(r, c) * 1e4) / 1e4;  // 4 digits
  ASSERT_EQ(rigidTransformIssue(rounded).kind, RigidTransformIssue::Kind::NotOrthonormal);
  const auto fixed = nearestRigidTransform(rounded);
  ASSERT_TRUE(fixed.has_value());
  EXPECT_TRUE(rigidTransformIssue(*fixed).ok());
  EXPECT_LT((*fixed - T).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_EQ(Eigen::Vector3d(fixed->topRightCorner<3, 1>()),
            Eigen::Vector3d(T.topRightCorner<3, 1>()));

  Eigen::Matrix4d scaled = T;
  scaled.topLeftCorner<3, 3>() *= 1.5;
  EXPECT_FALSE(nearestRigidTransform(scaled).has_value());
  Eigen::Matrix4d mirrored = T;
  mirrored.col(0).head<3>() *= -1.0;
  EXPECT_FALSE(nearestRigidTransform(mirrored).has_value());
  Eigen::Matrix4d nan = T;
  nan(0, 3) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(nearestRigidTransform(nan).has_value());
}

}  // namespace
}  // namespace fj::core
