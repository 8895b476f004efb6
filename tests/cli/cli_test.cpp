// fingerjoint-cli detect on bad and odd inputs: a clear one-line error, a non-zero exit code, never
// a crash or a partial JSON file; one bad image in a batch does not stop the others.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "test_util.h"

namespace fj::test {
namespace {

using nlohmann::json;

const std::string kCli = FJ_CLI;

// A simple hand-like silhouette (palm, four fingers, thumb) on a dark table, and the empty table.
void drawHandPair(const std::filesystem::path& image, const std::filesystem::path& background,
                  cv::Size size = {320, 240}) {
  cv::Mat table(size, CV_8UC3, cv::Scalar(40, 35, 30));
  cv::Mat hand = table.clone();
  const cv::Scalar skin(120, 150, 200);
  const double s = size.width / 320.0;
  auto P = [&](double x, double y) {
    return cv::Point(static_cast<int>(x * s), static_cast<int>(y * s));
  };
  cv::rectangle(hand, P(110, 0), P(200, 120), skin, cv::FILLED);  // forearm and palm
  cv::ellipse(hand, P(155, 120), cv::Size(static_cast<int>(50 * s), static_cast<int>(30 * s)), 0, 0,
              360, skin, cv::FILLED);
  const double xs[4] = {118, 142, 166, 190};
  const double lens[4] = {60, 70, 66, 50};
  for (int i = 0; i < 4; ++i)
    cv::line(hand, P(xs[i], 120), P(xs[i], 120 + lens[i]), skin, static_cast<int>(18 * s));
  cv::line(hand, P(200, 90), P(245, 130), skin, static_cast<int>(20 * s));  // thumb
  cv::imwrite(image.string(), hand);
  cv::imwrite(background.string(), table);
}

json readJson(const std::filesystem::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

int lineCount(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

TEST(CliDetect, GoodImageWritesCompleteJson) {
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  const auto r = run(kCli + " detect --background " + quote(dir / "bg.png") + " --json " +
                     quote(dir / "out.json") + " --overlay " + quote(dir / "ov") + " " +
                     quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json j = readJson(dir / "out.json");
  EXPECT_EQ(j["version"], 1);
  ASSERT_EQ(j["images"].size(), 1u);
  const json& e = j["images"][0];
  EXPECT_EQ(e["width"], 320);
  EXPECT_EQ(e["height"], 240);
  EXPECT_NE(e["status"], "error");
  for (const char* key :
       {"file", "status", "reasons", "hand", "finger_width_px", "fingers", "gaps", "timing_ms"})
    EXPECT_TRUE(e.contains(key)) << key;
  EXPECT_TRUE(std::filesystem::exists(dir / "ov" / "hand_overlay.png"));
}

TEST(CliDetect, MissingFileIsReportedAndOthersProcessed) {
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  const auto r = run(kCli + " detect --json " + quote(dir / "out.json") + " " +
                     quote(dir / "missing.png") + " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("missing.png"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no such file"), std::string::npos) << r.output;
  EXPECT_EQ(lineCount(r.output), 1) << r.output;
  const json j = readJson(dir / "out.json");
  ASSERT_EQ(j["images"].size(), 2u);
  EXPECT_EQ(j["images"][0]["status"], "error");
  EXPECT_EQ(j["images"][0]["reasons"][0], "image_unreadable");
  EXPECT_NE(j["images"][1]["status"], "error");
}

struct BadFileCase {
  const char* name;
  std::string bytes;
  const char* message;  // part of the expected error line
};

void PrintTo(const BadFileCase& c, std::ostream* os) {
  *os << c.name;
}

class CliBadFile : public ::testing::TestWithParam<BadFileCase> {};

TEST_P(CliBadFile, GivesOneClearLineAndErrorEntry) {
  TempDir dir;
  const BadFileCase& c = GetParam();
  writeBytes(dir / c.name, c.bytes);
  const auto r =
      run(kCli + " detect --json " + quote(dir / "out.json") + " " + quote(dir / c.name));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(lineCount(r.output), 1) << r.output;
  EXPECT_NE(r.output.find(c.name), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.message), std::string::npos) << r.output;
  const json j = readJson(dir / "out.json");
  EXPECT_EQ(j["images"][0]["status"], "error");
  EXPECT_FALSE(j["images"][0]["message"].get<std::string>().empty());
}

std::string encoded(const char* ext, const cv::Mat& m) {
  std::vector<uchar> buf;
  cv::imencode(ext, m, buf);
  return {buf.begin(), buf.end()};
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadFile,
    ::testing::Values(
        BadFileCase{"empty.png", "", "empty"},
        BadFileCase{"text.png", "this is not an image\n", "not a readable image"},
        BadFileCase{"cut.jpg",
                    encoded(".jpg", cv::Mat(64, 64, CV_8UC3, cv::Scalar(1, 2, 3))).substr(0, 300),
                    "truncated"},
        BadFileCase{"cut.png",
                    encoded(".png", cv::Mat(64, 64, CV_8UC3, cv::Scalar(9, 8, 7))).substr(0, 60),
                    "truncated"},
        BadFileCase{"dot.png", encoded(".png", cv::Mat(1, 1, CV_8UC3, cv::Scalar(0))), "1x1 px"},
        BadFileCase{"strip.png", encoded(".png", cv::Mat(8000, 3, CV_8UC3, cv::Scalar(0))),
                    "3x8000 px"}),
    [](const auto& param_info) {
      std::string n = param_info.param.name;
      std::replace(n.begin(), n.end(), '.', '_');
      return n;
    });

TEST(CliDetect, BackgroundOfAnotherSizeIsAnErrorPerImage) {
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  cv::imwrite((dir / "bg_small.png").string(), cv::Mat(100, 100, CV_8UC3, cv::Scalar(40, 35, 30)));
  const auto r = run(kCli + " detect --background " + quote(dir / "bg_small.png") + " --json " +
                     quote(dir / "out.json") + " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("100x100"), std::string::npos) << r.output;
  const json j = readJson(dir / "out.json");
  EXPECT_EQ(j["images"][0]["status"], "error");
  EXPECT_EQ(j["images"][0]["reasons"][0], "background_size_mismatch");
}

TEST(CliDetect, UnreadableBackgroundOrOptionsStopBeforeWriting) {
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  writeBytes(dir / "bad.yaml",
             "fingerjoint_detector_options:\n  segmentation:\n    ratio_threshold: 0.2\n");
  auto r = run(kCli + " detect --options " + quote(dir / "bad.yaml") + " --json " +
               quote(dir / "out.json") + " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("ratio_threshold"), std::string::npos) << r.output;
  EXPECT_EQ(lineCount(r.output), 1) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));

  writeBytes(dir / "garbage.yaml", "::: {{{{\n");
  r = run(kCli + " detect --options " + quote(dir / "garbage.yaml") + " --json " +
          quote(dir / "out.json") + " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("garbage.yaml"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));

  r = run(kCli + " detect --background " + quote(dir / "nothere.png") + " --json " +
          quote(dir / "out.json") + " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("nothere.png"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));
}

TEST(CliDetect, GreyAlphaAnd16BitImagesAreConverted) {
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  const cv::Mat colour = cv::imread((dir / "hand.png").string());
  cv::Mat grey, bgra, deep;
  cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(colour, bgra, cv::COLOR_BGR2BGRA);
  colour.convertTo(deep, CV_16UC3, 257.0);
  cv::imwrite((dir / "grey.png").string(), grey);
  cv::imwrite((dir / "alpha.png").string(), bgra);
  cv::imwrite((dir / "deep.png").string(), deep);
  const auto r =
      run(kCli + " detect --json " + quote(dir / "out.json") + " " + quote(dir / "grey.png") + " " +
          quote(dir / "alpha.png") + " " + quote(dir / "deep.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json j = readJson(dir / "out.json");
  ASSERT_EQ(j["images"].size(), 3u);
  for (const auto& e : j["images"]) {
    EXPECT_NE(e["status"], "error") << e.dump();
    EXPECT_EQ(e["width"], 320);
  }
}

TEST(CliDetect, UsageErrorsExitNonZero) {
  EXPECT_NE(run(kCli + " detect").exit_code, 0);
  const auto unknown = run(kCli + " frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("unknown command 'frobnicate'"), std::string::npos)
      << unknown.output;
  const auto v = run(kCli + " --version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("fingerjoint-cli"), std::string::npos);
}

TEST(CliDetect, UnwritableJsonTargetIsAnError) {
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  const auto r = run(kCli + " detect --json " + quote(dir / "no" / "such" / "dir" / "out.json") +
                     " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("out.json"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fj::test

namespace fj::test {
namespace {

TEST(CliDetect, VeryWideImageIsProcessedNotAborted) {
  // 7000 px wide: decimated by a factor of 18, beyond the fast path's 16 (it used to abort).
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  cv::imwrite((dir / "wide.png").string(), cv::Mat(64, 7000, CV_8UC3, cv::Scalar(40, 40, 40)));
  const auto r = run(kCli + " detect --json " + quote(dir / "out.json") + " " +
                     quote(dir / "wide.png") + " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json j = readJson(dir / "out.json");
  ASSERT_EQ(j["images"].size(), 2u);
  EXPECT_EQ(j["images"][0]["width"], 7000);
  EXPECT_EQ(j["images"][0]["status"], "no_hand");
  EXPECT_NE(j["images"][1]["status"], "error");
}

TEST(CliDetect, FileNameThatIsNotUtf8IsReportedNotAborted) {
  // A Latin-1 file name (byte 0xFF): the JSON holds U+FFFD in its place, the others still run.
  TempDir dir;
  drawHandPair(dir / "hand.png", dir / "bg.png");
  const std::string latin1 = (dir / "h\xff.png").string();
  std::filesystem::copy_file(dir / "hand.png", latin1);
  const auto r = run(kCli + " detect --json " + quote(dir / "out.json") + " " + quote(latin1) +
                     " " + quote(dir / "hand.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const json j = readJson(dir / "out.json");
  ASSERT_EQ(j["images"].size(), 2u);
  EXPECT_NE(j["images"][0]["file"].get<std::string>().find("h\xef\xbf\xbd.png"),
            std::string::npos);
  EXPECT_NE(j["images"][0]["status"], "error");
}

TEST(CliDetect, OverlaysOfSameNamedInputsDoNotReplaceEachOther) {
  TempDir dir;
  std::filesystem::create_directories(dir / "a");
  std::filesystem::create_directories(dir / "b");
  drawHandPair(dir / "a" / "x.png", dir / "bg.png");
  drawHandPair(dir / "b" / "x.png", dir / "bg.png", {400, 300});
  const auto r = run(kCli + " detect --json " + quote(dir / "out.json") + " --overlay " +
                     quote(dir / "ov") + " " + quote(dir / "a" / "x.png") + " " +
                     quote(dir / "b" / "x.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(cv::imread((dir / "ov" / "x_overlay.png").string()).cols, 320);
  EXPECT_EQ(cv::imread((dir / "ov" / "x_2_overlay.png").string()).cols, 400);
  // An input that is itself called x_2 does not take the second x's overlay.
  drawHandPair(dir / "x_2.png", dir / "bg.png", {480, 360});
  const auto r2 = run(kCli + " detect --json " + quote(dir / "out2.json") + " --overlay " +
                      quote(dir / "ov2") + " " + quote(dir / "a" / "x.png") + " " +
                      quote(dir / "b" / "x.png") + " " + quote(dir / "x_2.png"));
  EXPECT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(cv::imread((dir / "ov2" / "x_2_overlay.png").string()).cols, 400);
  EXPECT_EQ(cv::imread((dir / "ov2" / "x_2_2_overlay.png").string()).cols, 480);
}

}  // namespace
}  // namespace fj::test
