// fingerjoint-cli calibrate and detect-stereo, run as the real executable on a generated stereo
// set.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "geometry/stereo_calibration.h"
#include "stereo/calibration_io.h"
#include "test_scenes.h"

namespace fj::test {
namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_code = -1;
  std::string output;
};

RunResult run(const std::string& args) {
  RunResult r;
  FILE* pipe = ::popen((std::string(FJ_CLI) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

// One generated set (2 pairs, 6 board pairs) for all tests of this file, kept in the build tree:
// ctest runs each test in its own process. Written to a private folder and renamed into place, so
// tests running in parallel never see half a set.
const fs::path& dataset() {
  static const fs::path set = [] {
    const fs::path target = fs::path(FJ_TEST_WORK_DIR) / "cli_stereo_set_v1";
    if (fs::exists(target / "truth.json")) return target;
    fs::create_directories(target.parent_path());
    const fs::path tmp = target.string() + ".tmp" + std::to_string(::getpid());
    const RunResult r =
        run("synth --stereo --count 2 --boards 6 --seed 4 --table light --out " + q(tmp));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::error_code ec;
    fs::rename(tmp, target, ec);  // fails when another process was quicker: use its set
    fs::remove_all(tmp, ec);
    return target;
  }();
  return set;
}

TEST(CliStereo, CalibratesFromGeneratedBoardsAndWritesBothFormats) {
  const fs::path& set = dataset();
  TempDir out;
  const RunResult r =
      run("calibrate --pairs " + q(set / "board") + " --board chessboard:9x6:25mm --out " +
          q(out / "calib.yaml") + " --ros " + q(out / "ros") + " --report " + q(out / "rep.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("used 6 of 6 pairs"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("RMS reprojection error left"), std::string::npos);
  EXPECT_NE(r.output.find("warning: no pair shows the board lying on the table"),
            std::string::npos);
  const core::StereoCalibration got = core::StereoCalibration::load(out / "calib.yaml");
  const core::StereoCalibration truth = core::StereoCalibration::load(set / "calibration.yaml");
  EXPECT_NEAR(got.baselineMm() / truth.baselineMm(), 1.0, 0.005);
  EXPECT_TRUE(got.rms_stereo_px.has_value());
  const core::StereoCalibration ros = core::loadRosCameraInfoPair(
      out / "ros" / "left.yaml", out / "ros" / "right.yaml", got.table_to_left, got.table_to_robot);
  EXPECT_NEAR(ros.baselineMm(), got.baselineMm(), 1e-6);
  std::ifstream rep(out / "rep.json");
  const nlohmann::json report = nlohmann::json::parse(rep);
  EXPECT_EQ(report["pairs"].size(), 6u);
  EXPECT_EQ(report["used_pairs"], 6);
}

TEST(CliStereo, DetectsJointsIn3dAndWritesTheDocumentedJson) {
  const fs::path& set = dataset();
  TempDir out;
  const RunResult r =
      run("detect-stereo --calibration " + q(set / "calibration.yaml") + " --background-left " +
          q(set / "background_left.png") + " --background-right " +
          q(set / "background_right.png") + " " + q(set / "left" / "0001.png") + " " +
          q(set / "right" / "0001.png") + " --json " + q(out / "out.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("0001.png"), std::string::npos);
  std::ifstream in(out / "out.json");
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["format"], "fingerjoint_stereo_detections");
  EXPECT_EQ(doc["version"], 1);
  ASSERT_EQ(doc["pairs"].size(), 1u);
  const auto& pair = doc["pairs"][0];
  EXPECT_EQ(pair["joints"].size(), 19u);
  for (const char* key : {"status", "hand", "joints", "targets", "left_detection",
                          "right_detection", "usable_joints"})
    EXPECT_TRUE(pair.contains(key)) << key;
  if (pair["status"] == "triangulated") {
    bool any = false;
    for (const auto& j : pair["joints"])
      if (j["usable"].get<bool>()) {
        any = true;
        EXPECT_EQ(j["table_mm"].size(), 3u);
        EXPECT_EQ(j["robot_mm"].size(), 3u);
        EXPECT_TRUE(j["reprojection_error_px"].contains("left"));
      }
    EXPECT_TRUE(any);
    EXPECT_NE(r.output.find("table x/y/z mm"), std::string::npos) << r.output;  // one pair: joints
  }

  // With the truth file: every pair, and the accuracy line.
  const RunResult t =
      run("detect-stereo --truth " + q(set / "truth.json") + " --json " + q(out / "all.json"));
  ASSERT_EQ(t.exit_code, 0) << t.output;
  EXPECT_NE(t.output.find("accuracy against"), std::string::npos) << t.output;
  std::ifstream all(out / "all.json");
  EXPECT_EQ(nlohmann::json::parse(all)["pairs"].size(), 2u);
}

// A rig calibrated elsewhere and kept as ROS camera_info files (baseline in metres) becomes the
// calibration YAML detect-stereo and the GUI load, with the table and robot frames given beside it;
// a right camera_info with its Tx in millimetres is refused, naming the file and the unit.
TEST(CliStereo, ImportsARosCameraInfoPairWithItsTableFrame) {
  const fs::path& set = dataset();
  TempDir out;
  const core::StereoCalibration truth = core::StereoCalibration::load(set / "calibration.yaml");
  const auto [lp, rp] = core::saveRosCameraInfoPair(truth, out / "ros");
  auto writeTransform = [](const fs::path& path, const Eigen::Matrix4d& m) {
    std::ofstream f(path);
    f.precision(17);
    for (int r = 0; r < 4; ++r)
      f << m(r, 0) << " " << m(r, 1) << " " << m(r, 2) << " " << m(r, 3) << "\n";
  };
  writeTransform(out / "table.txt", truth.table_to_left);
  writeTransform(out / "robot.txt", truth.table_to_robot);
  const RunResult r = run("import-ros --left " + q(lp) + " --right " + q(rp) + " --table " +
                          q(out / "table.txt") + " --robot " + q(out / "robot.txt") + " --out " +
                          q(out / "imported.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote"), std::string::npos) << r.output;
  const core::StereoCalibration got = core::StereoCalibration::load(out / "imported.yaml");
  EXPECT_NEAR(got.baselineMm(), truth.baselineMm(), 1e-6);
  EXPECT_LT((got.R - truth.R).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((got.T - truth.T).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(got.left.fx, truth.left.fx, 1e-9);
  EXPECT_LT((got.table_to_left - truth.table_to_left).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((got.table_to_robot - truth.table_to_robot).cwiseAbs().maxCoeff(), 1e-9);

  core::RosCameraInfo mm = core::loadRosCameraInfo(rp);
  mm.projection_matrix[3] *= 1000.0;
  core::saveRosCameraInfo(out / "right_mm.yaml", mm);
  const RunResult bad = run("import-ros --left " + q(lp) + " --right " + q(out / "right_mm.yaml") +
                            " --table " + q(out / "table.txt") + " --out " + q(out / "bad.yaml"));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find("right_mm.yaml"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("metres"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out / "bad.yaml"));

  const RunResult no_table =
      run("import-ros --left " + q(lp) + " --right " + q(rp) + " --out " + q(out / "x.yaml"));
  EXPECT_EQ(no_table.exit_code, 2);
  EXPECT_NE(no_table.output.find("--table"), std::string::npos) << no_table.output;
}

TEST(CliStereo, RefusesBadInputsWithAClearMessage) {
  const fs::path& set = dataset();
  TempDir out;
  std::ofstream(out / "bad.yaml") << "%YAML:1.0\n---\ncalibration_format: "
                                     "fingerjoint_stereo_calibration\nformat_version: 1\n";
  // A truth file whose calibration is no file name says so (it said "a calibration file is
  // needed").
  {
    std::ifstream in(set / "truth.json");
    nlohmann::json t = nlohmann::json::parse(in);
    t["calibration"] = 5;
    std::ofstream(set / "bad_truth.json") << t.dump();
  }
  const RunResult bad_truth =
      run("detect-stereo --truth " + q(set / "bad_truth.json") + " --json " + q(out / "t.json"));
  fs::remove(set / "bad_truth.json");
  EXPECT_EQ(bad_truth.exit_code, 2);
  EXPECT_NE(bad_truth.output.find("calibration: must be a file name"), std::string::npos)
      << bad_truth.output;

  RunResult r = run("detect-stereo --calibration " + q(out / "bad.yaml") + " " +
                    q(set / "left" / "0001.png") + " " + q(set / "right" / "0001.png") +
                    " --json " + q(out / "o.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("key 'left_image_width': is missing"), std::string::npos) << r.output;

  r = run("detect-stereo --calibration " + q(set / "calibration.yaml") + " " +
          q(set / "left" / "0001.png") + " --json " + q(out / "o.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("pairs"), std::string::npos) << r.output;

  r = run("detect-stereo --calibration " + q(set / "calibration.yaml") + " " +
          q(out / "missing.png") + " " + q(set / "right" / "0001.png") + " --json " +
          q(out / "o.json"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("missing.png"), std::string::npos) << r.output;

  r = run("calibrate --pairs " + q(set / "board") + " --board chessboard:9x6 --out " +
          q(out / "c.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("board"), std::string::npos) << r.output;

  r = run("calibrate --pairs " + q(set / "left") + " --board chessboard:9x6:25mm --out " +
          q(out / "c.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("no left images"), std::string::npos) << r.output;

  r = run("calibrate --pairs " + q(set / "board") + " --board charuco:10x7:25mm:18mm --out " +
          q(out / "c.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("board_not_found_both"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "c.yaml"));
}

}  // namespace
}  // namespace fj::test
