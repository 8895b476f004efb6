#include "stereo/calibration_io.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "stereo/rectification.h"
#include "test_scenes.h"

namespace fj::core {
namespace {

void expectSameCalibration(const StereoCalibration& a, const StereoCalibration& b, double tol) {
  for (const auto& [x, y] : {std::pair{&a.left, &b.left}, std::pair{&a.right, &b.right}}) {
    EXPECT_EQ(x->image_size, y->image_size);
    EXPECT_NEAR(x->fx, y->fx, tol);
    EXPECT_NEAR(x->fy, y->fy, tol);
    EXPECT_NEAR(x->cx, y->cx, tol);
    EXPECT_NEAR(x->cy, y->cy, tol);
    EXPECT_NEAR(x->distortion.k1, y->distortion.k1, tol);
    EXPECT_NEAR(x->distortion.p2, y->distortion.p2, tol);
    EXPECT_NEAR(x->distortion.k3, y->distortion.k3, tol);
  }
  EXPECT_LT((a.R - b.R).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((a.T - b.T).cwiseAbs().maxCoeff(), tol);
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(CalibrationFiles, RoundTripThroughOpenCvYamlAndRosCameraInfo) {
  StereoCalibration c = test::testRig({1024, 768});
  c.rms_left_px = 0.11;
  c.rms_stereo_px = 0.19;
  test::TempDir dir;
  c.save(dir / "calib.yaml");
  const StereoCalibration yaml = StereoCalibration::load(dir / "calib.yaml");
  expectSameCalibration(c, yaml, 1e-12);
  EXPECT_EQ(yaml.table_to_left, c.table_to_left);
  EXPECT_EQ(yaml.table_to_robot, c.table_to_robot);
  EXPECT_EQ(yaml.rms_stereo_px, 0.19);

  const auto [lp, rp] = saveRosCameraInfoPair(yaml, dir / "ros");
  EXPECT_EQ(lp, dir / "ros" / "left.yaml");
  const RosCameraInfo li = loadRosCameraInfo(lp), ri = loadRosCameraInfo(rp);
  EXPECT_EQ(li.camera_name, "left");
  EXPECT_EQ(ri.camera_name, "right");
  // The projection matrices are those the stereo pipeline rectifies with, their translation
  // column in metres as ROS has it: P_right(0,3) = -fx' * baseline (m); the left one has none.
  const StereoRectification rect = StereoRectification::compute(c);
  for (int i = 0; i < 12; ++i) {
    const double unit = i % 4 == 3 ? 1e-3 : 1.0;
    EXPECT_DOUBLE_EQ(li.projection_matrix[static_cast<std::size_t>(i)],
                     unit * rect.P1(i / 4, i % 4));
    EXPECT_DOUBLE_EQ(ri.projection_matrix[static_cast<std::size_t>(i)],
                     unit * rect.P2(i / 4, i % 4));
  }
  EXPECT_EQ(li.projection_matrix[3], 0.0);
  EXPECT_NEAR(-ri.projection_matrix[3] / ri.projection_matrix[0], c.baselineMm() / 1000.0, 1e-9);
  const StereoCalibration ros = loadRosCameraInfoPair(lp, rp, c.table_to_left, c.table_to_robot);
  expectSameCalibration(c, ros, 1e-9);
  EXPECT_NEAR(ros.baselineMm(), c.baselineMm(), 1e-9);
  // ... and back to the YAML, which still reads.
  ros.save(dir / "again.yaml");
  expectSameCalibration(c, StereoCalibration::load(dir / "again.yaml"), 1e-9);
}

// A stereo pair as ROS's camera_calibration writes it (its baseline in metres: Tx = -fx' * 0.12),
// read as the 120 mm rig it describes; the same pair with Tx in millimetres is refused, as it would
// put the cameras 120 m apart.
TEST(CalibrationFiles, ReadsRosPairsInMetresAndRefusesMillimetres) {
  const std::string left_text = R"(image_width: 1024
image_height: 768
camera_name: narrow_stereo/left
camera_matrix:
  rows: 3
  cols: 3
  data: [1536.0, 0.0, 511.5, 0.0, 1536.0, 383.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [1536.0, 0.0, 511.5, 0.0, 0.0, 1536.0, 383.5, 0.0, 0.0, 0.0, 1.0, 0.0]
)";
  std::string right_text = std::regex_replace(left_text, std::regex("/left"), "/right");
  right_text = std::regex_replace(right_text, std::regex("511.5, 0.0, 0.0, 1536.0"),
                                  "511.5, -184.32, 0.0, 1536.0");  // -1536 * 0.12 m
  const RosCameraInfo l = parseRosCameraInfo(left_text, "left.yaml");
  const RosCameraInfo r = parseRosCameraInfo(right_text, "right.yaml");
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  const StereoCalibration c = stereoFromRosCameraInfo(l, r, "left.yaml", "right.yaml", I, I);
  EXPECT_NEAR(c.baselineMm(), 120.0, 1e-9);
  EXPECT_NEAR(c.T.x(), -120.0, 1e-9);  // the right camera 120 mm along +x of the left one

  RosCameraInfo mm = r;
  mm.projection_matrix[3] = -1536.0 * 120.0;
  const std::string m =
      errorOf([&] { stereoFromRosCameraInfo(l, mm, "left.yaml", "right.yaml", I, I); });
  EXPECT_NE(m.find("right.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("metres"), std::string::npos) << m;
  EXPECT_NE(m.find("120 m"), std::string::npos) << m;
}

TEST(CalibrationFiles, RefusesInconsistentRosPairs) {
  const StereoCalibration c = test::testRig({1024, 768});
  const auto [l, r] = rectifiedRosCameraInfoPair(c);
  const Eigen::Matrix4d I = Eigen::Matrix4d::Identity();
  auto load = [&](const RosCameraInfo& a, const RosCameraInfo& b) {
    return [a, b, I] { stereoFromRosCameraInfo(a, b, "left.yaml", "right.yaml", I, I); };
  };
  EXPECT_NO_THROW(load(l, r)());

  std::string m = errorOf(load(r, l));  // swapped
  EXPECT_NE(m.find("left.yaml"), std::string::npos) << m;
  EXPECT_NE(m.find("swapped"), std::string::npos) << m;

  RosCameraInfo bad = r;
  bad.image_width = 800;
  bad.camera_matrix[2] = 400;
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("differs from the left camera"), std::string::npos) << m;

  bad = r;
  bad.projection_matrix[0] *= 1.01;
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("focal length"), std::string::npos) << m;

  bad = r;
  bad.projection_matrix[3] = 0.0;
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("no baseline"), std::string::npos) << m;

  bad = r;
  bad.projection_matrix[6] += 3.0;  // cy'
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("rows of a rectified pair"), std::string::npos) << m;

  bad = r;
  bad.rectification_matrix[0] = 2.0;
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("rectification_matrix"), std::string::npos) << m;

  bad = r;
  bad.projection_matrix[10] = 2.0;
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("projection_matrix"), std::string::npos) << m;

  bad = r;
  bad.camera_matrix[1] = 0.5;  // skew
  m = errorOf(load(l, bad));
  EXPECT_NE(m.find("camera_matrix"), std::string::npos) << m;
}

TEST(CalibrationFiles, RefusesBadCalibrationYamlNamingTheKey) {
  test::TempDir dir;
  const StereoCalibration c = test::testRig();
  const std::string good = c.toYaml();
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string y = good;
    const std::size_t at = y.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    y.replace(at, from.size(), to);
    writeFileAtomically(dir / "bad.yaml", y);
    return errorOf([&] { StereoCalibration::load(dir / "bad.yaml"); });
  };
  EXPECT_NE(broken("left_distortion_model: plumb_bob", "left_distortion_model: equidistant")
                .find("left_distortion_model"),
            std::string::npos);
  EXPECT_NE(broken("right_image_height: 480", "right_image_height: 960").find("right_image_width"),
            std::string::npos);
  EXPECT_NE(broken("format_version: 1", "format_version: 7").find("format_version"),
            std::string::npos);
  // 2^32 + 640: OpenCV's reader would keep the low 32 bits, a plausible 640.
  EXPECT_NE(broken("left_image_width: 640", "left_image_width: 4294967936").find("32 bits"),
            std::string::npos);
  writeFileAtomically(dir / "empty.yaml", "");
  EXPECT_NE(errorOf([&] { StereoCalibration::load(dir / "empty.yaml"); }).find("empty"),
            std::string::npos);
  writeFileAtomically(dir / "ros.yaml", "image_width: 640\nimage_height: 480\n");
  const std::string ros = errorOf([&] { StereoCalibration::load(dir / "ros.yaml"); });
  EXPECT_NE(ros.find("ros.yaml"), std::string::npos) << ros;
  EXPECT_THROW(StereoCalibration::load(dir / "missing.yaml"), Error);
}

TEST(CalibrationFiles, ReadsRigidTransformsInTheirForms) {
  test::TempDir dir;
  const StereoCalibration c = test::testRig();
  writeFileAtomically(dir / "t.txt", rigidTransformText(c.table_to_robot));
  EXPECT_EQ(loadRigidTransform(dir / "t.txt"), c.table_to_robot);
  writeFileAtomically(dir / "brackets.txt",
                      "# hand-eye result\n[[0, -1, 0, 10], [1, 0, 0, 20],\n [0, 0, 1, -5], "
                      "[0, 0, 0, 1]]\n");
  const Eigen::Matrix4d b = loadRigidTransform(dir / "brackets.txt");
  EXPECT_EQ(b(0, 1), -1.0);
  EXPECT_EQ(b(2, 3), -5.0);
  c.save(dir / "calib.yaml");  // the table_to_robot of a calibration file
  EXPECT_EQ(loadRigidTransform(dir / "calib.yaml"), c.table_to_robot);

  // JSON with a plain list of rows, as detect-stereo and the exported targets write it.
  writeFileAtomically(dir / "targets.json",
                      "{\"format\": \"fingerjoint_scan_targets\", \"table_to_robot\": [[0, 1, 0, "
                      "-350.5], [-1, 0, 0, 120], [0, 0, 1, 40], [0, 0, 0, 1]]}\n");
  const Eigen::Matrix4d j = loadRigidTransform(dir / "targets.json");
  EXPECT_EQ(j(0, 1), 1.0);
  EXPECT_EQ(j(1, 0), -1.0);
  EXPECT_EQ(j(0, 3), -350.5);
  // detect-stereo's own output holds null and true elsewhere (OpenCV's JSON reader refuses them).
  writeFileAtomically(dir / "stereo.json",
                      "{\"format\": \"fingerjoint_stereo_detections\", \"pairs\": [{\"hand\": "
                      "null, \"rectified\": true}], \"table_to_robot\": [[0, 1, 0, -350.5], [-1, "
                      "0, 0, 120], [0, 0, 1, 40], [0, 0, 0, 1]]}\n");
  EXPECT_EQ(loadRigidTransform(dir / "stereo.json"), j);
  // OpenCV's own JSON matrix, and a null table_to_robot beside a transform.
  writeFileAtomically(dir / "opencv.json",
                      "{\"table_to_robot\": {\"type_id\": \"opencv-matrix\", \"rows\": 4, "
                      "\"cols\": 4, \"dt\": \"d\", \"data\": [0, 1, 0, -350.5, -1, 0, 0, 120, 0, 0, "
                      "1, 40, 0, 0, 0, 1]}}\n");
  EXPECT_EQ(loadRigidTransform(dir / "opencv.json"), j);
  writeFileAtomically(dir / "null.json",
                      "{\"table_to_robot\": null, \"transform\": [[0, 1, 0, -350.5], [-1, 0, 0, "
                      "120], [0, 0, 1, 40], [0, 0, 0, 1]]}\n");
  EXPECT_EQ(loadRigidTransform(dir / "null.json"), j);
  writeFileAtomically(dir / "photo.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16));
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "photo.png"); }).find("not a text file"),
            std::string::npos);
  writeFileAtomically(dir / "flat.yaml",
                      "%YAML:1.0\n---\ntransform: [1, 0, 0, 5, 0, 1, 0, 6, 0, "
                      "0, 1, 7, 0, 0, 0, 1]\n");
  EXPECT_EQ(loadRigidTransform(dir / "flat.yaml")(1, 3), 6.0);
  writeFileAtomically(
      dir / "ragged.json",
      "{\"table_to_robot\": [[1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]}");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "ragged.json"); }).find("4 numbers"),
            std::string::npos);
  writeFileAtomically(dir / "nokey.json", "{\"rotation\": [1, 0, 0]}");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "nokey.json"); }).find("table_to_robot"),
            std::string::npos);
  writeFileAtomically(dir / "broken.json", "{\"table_to_robot\": [[1, 0, 0, 0], [0, 1");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "broken.json"); }).find("broken.json"),
            std::string::npos);

  writeFileAtomically(dir / "short.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "short.txt"); }).find("16 numbers"),
            std::string::npos);
  writeFileAtomically(dir / "word.txt", "1 0 0 0\n0 1 0 x\n0 0 1 0\n0 0 0 1\n");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "word.txt"); }).find("line 2"),
            std::string::npos);
  writeFileAtomically(dir / "scaled.txt", "2 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "scaled.txt"); }).find("orthonormal"),
            std::string::npos);
  writeFileAtomically(dir / "row.txt", "1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 1 1\n");
  EXPECT_NE(errorOf([&] { loadRigidTransform(dir / "row.txt"); }).find("bottom row"),
            std::string::npos);
}

}  // namespace
}  // namespace fj::core
