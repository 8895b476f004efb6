// Runs the real fingerjoint-cli executable (path from the build: FJ_CLI_EXECUTABLE).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>

#include "geometry/stereo_calibration.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("fj_synth_cli_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct Result {
  int code = -1;
  std::string err;
};

Result runCli(const std::string& args, const fs::path& dir) {
  const fs::path err_file = dir / "stderr.txt";
  const std::string cmd = std::string("\"") + FJ_CLI_EXECUTABLE + "\" " + args +
                          " >/dev/null 2>\"" + err_file.string() + "\"";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  fs::remove(err_file);
  return r;
}

nlohmann::json readJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

TEST(SynthCli, MonoWritesImagesBackgroundsAndCocoLabels) {
  const TempDir tmp;
  const fs::path out = tmp.path() / "set";
  const Result r =
      runCli("synth --count 3 --seed 9 --size 320x240 --table mixed --out \"" + out.string() + "\"",
             tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = readJson(out / "labels.json");
  ASSERT_EQ(j["images"].size(), 3u);
  ASSERT_EQ(j["annotations"].size(), 3u);
  ASSERT_EQ(j["categories"].size(), 1u);
  EXPECT_EQ(j["categories"][0]["name"], "hand");
  ASSERT_EQ(j["categories"][0]["keypoints"].size(), 21u);
  EXPECT_EQ(j["categories"][0]["keypoints"][0], "wrist");
  EXPECT_EQ(j["categories"][0]["keypoints"][3], "thumb_ip");
  EXPECT_EQ(j["categories"][0]["keypoints"][20], "little_tip");
  EXPECT_TRUE(j["info"].contains("description"));
  for (int i = 0; i < 3; ++i) {
    const auto& im = j["images"][i];
    const auto& an = j["annotations"][i];
    EXPECT_EQ(im["id"], i + 1);
    EXPECT_EQ(an["image_id"], im["id"]);
    EXPECT_EQ(an["category_id"], 1);
    EXPECT_EQ(im["width"], 320);
    EXPECT_EQ(im["height"], 240);
    EXPECT_EQ(im["view"], "dorsal");
    EXPECT_TRUE(im["hand"] == "left" || im["hand"] == "right");
    EXPECT_TRUE(im["table"] == "dark" || im["table"] == "light");
    EXPECT_GT(im["finger_width_px"].get<double>(), 5.0);
    for (const char* g : {"thumb_index", "index_middle", "middle_ring", "ring_little"})
      EXPECT_EQ(im["gaps"][g].size(), 3u) << g;
    EXPECT_TRUE(im.contains("motion_blur"));
    EXPECT_TRUE(im.contains("fully_inside"));
    const fs::path image = out / "images" / im["file_name"].get<std::string>();
    const fs::path background = out / im["background"].get<std::string>();  // relative to labels.json
    ASSERT_TRUE(fs::exists(image)) << image;
    ASSERT_TRUE(fs::exists(background)) << background;
    EXPECT_EQ(background.parent_path().filename(), "backgrounds");
    const cv::Mat img = cv::imread(image.string());
    EXPECT_EQ(img.cols, 320);
    EXPECT_EQ(img.rows, 240);
    ASSERT_EQ(an["keypoints"].size(), 63u);
    ASSERT_EQ(an["keypoints_3d_mm"].size(), 63u);
    int visible = 0;
    for (int k = 0; k < 21; ++k) visible += an["keypoints"][3 * k + 2].get<int>() > 0;
    EXPECT_EQ(an["num_keypoints"], visible);
  }
  // No temporary files are left behind.
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().rfind('.', 0), std::string::npos) << e.path();
  // Same seed, same bytes.
  const fs::path again = tmp.path() / "again";
  ASSERT_EQ(
      runCli("synth --count 1 --seed 9 --size 320x240 --out \"" + again.string() + "\"", tmp.path())
          .code,
      0);
  const cv::Mat a = cv::imread((out / "images" / "0001.png").string());
  const cv::Mat b = cv::imread((again / "images" / "0001.png").string());
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  // A folder that holds a set is not written over without --overwrite: its labels stay.
  const std::string labels_before = readJson(out / "labels.json").dump();
  const Result refused = runCli("synth --count 1 --seed 3 --size 320x240 --out \"" +
                                    out.string() + "\"",
                                tmp.path());
  EXPECT_EQ(refused.code, 2);
  EXPECT_NE(refused.err.find("not empty"), std::string::npos) << refused.err;
  EXPECT_EQ(readJson(out / "labels.json").dump(), labels_before);
  const Result forced = runCli("synth --count 1 --seed 3 --size 320x240 --overwrite --out \"" +
                                   out.string() + "\"",
                               tmp.path());
  EXPECT_EQ(forced.code, 0) << forced.err;
  EXPECT_EQ(readJson(out / "labels.json")["images"].size(), 1u);
}

TEST(SynthCli, SequenceKeepsOneHand) {
  const TempDir tmp;
  const fs::path out = tmp.path() / "seq";
  ASSERT_EQ(
      runCli("synth --sequence --count 3 --size 256x192 --out \"" + out.string() + "\"", tmp.path())
          .code,
      0);
  const nlohmann::json j = readJson(out / "labels.json");
  ASSERT_EQ(j["images"].size(), 3u);
  EXPECT_EQ(j["images"][0]["subject_id"], j["images"][2]["subject_id"]);
  EXPECT_EQ(j["info"]["mode"], "sequence");
}

TEST(SynthCli, StereoWritesCalibrationPairsBoardsAndTruth) {
  const TempDir tmp;
  const fs::path out = tmp.path() / "stereo";
  const Result r = runCli(
      "synth --stereo --count 2 --seed 4 --size 320x240 --boards 2 --out \"" + out.string() + "\"",
      tmp.path());
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f :
       {"calibration.yaml", "background_left.png", "background_right.png", "left/0001.png",
        "right/0002.png", "board/left_01.png", "board/right_02.png", "truth.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const StereoCalibration cal = StereoCalibration::load(out / "calibration.yaml");
  EXPECT_NEAR(cal.baselineMm(), 120.0, 1.0);
  const nlohmann::json j = readJson(out / "truth.json");
  ASSERT_EQ(j["pairs"].size(), 2u);
  ASSERT_EQ(j["boards"].size(), 2u);
  EXPECT_EQ(j["boards"][0]["corners"].size(), 54u);
  // The 2D truth of both images triangulates to the 3D truth.
  cv::Mat Pl(3, 4, CV_64F), Pr(3, 4, CV_64F);
  for (int r0 = 0; r0 < 3; ++r0) {
    for (int c = 0; c < 3; ++c) {
      Pl.at<double>(r0, c) = cal.left.R(r0, c);
      Pr.at<double>(r0, c) = cal.right.R(r0, c);
    }
    Pl.at<double>(r0, 3) = cal.left.t(r0);
    Pr.at<double>(r0, 3) = cal.right.t(r0);
  }
  for (const auto& pair : j["pairs"]) {
    ASSERT_EQ(pair["keypoints"].size(), 21u);
    EXPECT_TRUE(fs::exists(out / pair["left"].get<std::string>()));
    for (const auto& kp : pair["keypoints"]) {
      const Eigen::Vector2d l(kp["left"][0].get<double>(), kp["left"][1].get<double>());
      const Eigen::Vector2d rr(kp["right"][0].get<double>(), kp["right"][1].get<double>());
      const Eigen::Vector3d truth(kp["table_mm"][0].get<double>(), kp["table_mm"][1].get<double>(),
                                  kp["table_mm"][2].get<double>());
      const Eigen::Vector2d nl = cal.left.pixelToNormalized(l),
                            nr = cal.right.pixelToNormalized(rr);
      cv::Mat X;
      cv::triangulatePoints(Pl, Pr, cv::Mat(cv::Point2d(nl.x(), nl.y())),
                            cv::Mat(cv::Point2d(nr.x(), nr.y())), X);
      const Eigen::Vector3d p(X.at<double>(0) / X.at<double>(3), X.at<double>(1) / X.at<double>(3),
                              X.at<double>(2) / X.at<double>(3));
      EXPECT_LT((p - truth).norm(), 0.01) << kp["name"];
    }
  }
}

TEST(SynthCli, BadArgumentsGiveOneLineAndExitCode2) {
  const TempDir tmp;
  const fs::path file = tmp.path() / "a_file";
  std::ofstream(file) << "x";
  const std::string out = " --out \"" + (tmp.path() / "o").string() + "\"";
  for (const std::string& args :
       {std::string("synth --count 0") + out, std::string("synth --count -3") + out,
        std::string("synth --count many") + out, std::string("synth --size 10x10") + out,
        std::string("synth --size 9000x100") + out, std::string("synth --size big") + out,
        std::string("synth --table wood") + out, std::string("synth --motion-blur 2") + out,
        std::string("synth --seed -1") + out, "synth --out \"" + (file / "sub").string() + "\"",
        std::string("synth --count 1 --no-such-option") + out}) {
    const Result r = runCli(args, tmp.path());
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    if (args.find("--no-such-option") == std::string::npos) {
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "o" / "labels.json"));
}

}  // namespace
}  // namespace fj::core
