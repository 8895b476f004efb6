#include "eval/report.h"

#include <gtest/gtest.h>

#include <sstream>

#include "constructed.h"
#include "detector/errors.h"
#include "test_util.h"

namespace fj::core {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream ss(line);
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) out.push_back(l);
  return out;
}

EvalRun constructedRun(bool sequence) {
  EvalRun run;
  run.config.labels = "labels.json";
  run.images_dir = "images";
  run.sequence = sequence;
  const std::vector<ImageLabels> labels = {truthLabels("a.png"), truthLabels("b.png"),
                                           truthLabels("c.png")};
  run.images.push_back(scored("a.png", detection({1, 2}), &labels[0]));
  run.images.push_back(scored("b.png", detection({-3, 0}), &labels[1]));
  ImageEval missing = scored("c.png", DetectionResult{}, &labels[2]);
  missing.missing = true;
  missing.error = "images/c.png: no such file";
  run.images.push_back(missing);
  SummaryOptions o;
  o.sequence = sequence;
  run.summary = summarise(run.images, o);
  return run;
}

TEST(PerJointCsv, DocumentedColumnsAndRows) {
  const EvalRun run = constructedRun(false);
  const std::vector<std::string> rows = lines(perJointCsv(run.summary));
  const std::vector<std::string> header = splitCsv(rows.at(0));
  const std::vector<std::string> first = {
      "joint",          "kind",        "finger",    "labelled",        "detected",
      "detection_rate", "d_median_px", "d_p90_px",  "d_mean_px",       "d_max_px",
      "d_median_fw",    "d_p90_fw",    "d_mean_fw", "within_30px",     "within_0_25fw",
      "within_0_5fw",   "w_mean_px",   "w_sd_px",   "w_median_abs_px", "w_p90_abs_px",
      "w_mean_fw",      "w_sd_fw",     "h_mean_px", "h_sd_px",         "h_median_abs_px",
      "h_p90_abs_px",   "h_mean_fw",   "h_sd_fw"};
  ASSERT_GE(header.size(), first.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(header[i], first[i]);
  // 3 error types x (7 px bins + 6 FW bins).
  EXPECT_EQ(header.size(), first.size() + 3 * 13);
  EXPECT_EQ(header[first.size()], "d_bin_px_0-5px");
  EXPECT_EQ(header.back(), "h_bin_fw_gt0.5fw");
  // 16 joints (15 + one gap), 4 kinds, "all".
  ASSERT_EQ(rows.size(), 1u + 16 + 4 + 1);
  const std::vector<std::string> thumb = splitCsv(rows[1]);
  EXPECT_EQ(thumb[0], "thumb_mcp");
  EXPECT_EQ(thumb[1], "mcp");
  EXPECT_EQ(thumb[2], "thumb");
  EXPECT_EQ(thumb[3], "2");  // labelled in the two evaluated images
  EXPECT_EQ(thumb[4], "2");
  EXPECT_EQ(thumb[6], "2.618");  // median of d = sqrt(5) and 3
  for (const auto& r : rows) EXPECT_EQ(splitCsv(r).size(), header.size()) << r;
  EXPECT_EQ(splitCsv(rows.back())[0], "all");
  EXPECT_EQ(splitCsv(rows[rows.size() - 2])[0], "all_gap");
}

TEST(ReportJson, TopLevelKeysAndCounts) {
  ReportFiles files;
  files.plots = {"cumulative_px.png"};
  const EvalRun run = constructedRun(false);
  const nlohmann::ordered_json j = reportJson(run, files);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  const std::vector<std::string> expected = {
      "version",   "generator", "inputs",     "definitions",  "counts",    "overall", "per_kind",
      "per_joint", "splits",    "handedness", "verification", "timing_ms", "boxes",   "jitter",
      "worst",     "plots",     "notes",      "problems",     "images"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["counts"]["missing"], 1);
  EXPECT_EQ(j["counts"]["evaluated"], 2);
  EXPECT_EQ(j["problems"].size(), 1u);
  EXPECT_EQ(j["problems"][0]["kind"], "missing");
  EXPECT_EQ(j["per_joint"].size(), 16u);
  EXPECT_EQ(j["images"].size(), 3u);
  EXPECT_EQ(j["images"][0]["points"].size(), 16u);
  EXPECT_TRUE(j["jitter"].is_null());
  EXPECT_TRUE(j["overall"]["d"]["bins_px"].contains("gt30px"));
  EXPECT_DOUBLE_EQ(j["overall"]["d"]["within_0_5fw"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["overall"]["detection_rate"].get<double>(), 1.0);
  EXPECT_TRUE(j["timing_ms"]["accepted"].contains("centre_rotation"));
}

TEST(WriteReport, FilesWrittenAndSequenceGetsJitter) {
  test::TempFolder tmp;
  const EvalRun run = constructedRun(true);
  prepareReportFolder(tmp / "out");
  writeReport(run, {}, tmp / "out");
  for (const char* f : {"report.json", "per_joint.csv", "report.md", "jitter.csv"})
    EXPECT_TRUE(std::filesystem::exists(tmp / "out" / f)) << f;
  const auto jl = lines(test::slurp(tmp / "out" / "jitter.csv"));
  EXPECT_EQ(
      jl.at(0),
      "joint,frames,steps,mean_x_px,mean_y_px,sd_px,sd_x_px,sd_y_px,max_step_px,sd_fw,max_step_fw");
  EXPECT_EQ(jl.size(), 1u + 19);  // tips, PIPs, MCPs and four gaps detected
  const std::string md = test::slurp(tmp / "out" / "report.md");
  EXPECT_NE(md.find("## Timing"), std::string::npos);
  EXPECT_NE(md.find("## Jitter"), std::string::npos);
  EXPECT_NE(md.find("images/c.png: no such file"), std::string::npos);
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(tmp / "out")) {
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
    ++files;
  }
  EXPECT_EQ(files, 4);
}

TEST(WriteReport, UnwritableFolderIsAClearError) {
  test::TempFolder tmp;
  test::spit(tmp / "file", "x");
  try {
    prepareReportFolder(tmp / "file" / "report");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::WriteFailed);
    EXPECT_NE(std::string(e.what()).find((tmp / "file" / "report").string()), std::string::npos)
        << e.what();
  }
}

TEST(EvaluationOverlay, EnlargesSmallFramesAndDrawsTheTruth) {
  const ImageLabels lab = truthLabels("a.png");
  const ImageEval im = scored("a.png", detection({0, 15}), &lab);  // 0.75 FW: failure rings
  const cv::Mat frame(300, 400, CV_8UC3, cv::Scalar(40, 40, 40));
  const cv::Mat out = drawEvaluationOverlay(frame, im);
  EXPECT_EQ(out.cols, 800);
  EXPECT_EQ(out.rows, 600);
  // White truth squares around (2 * 100 + 0.5, 2 * 200 + 0.5) and red rings.
  int white = 0, red = 0;
  for (int y = 0; y < out.rows; ++y)
    for (int x = 0; x < out.cols; ++x) {
      const cv::Vec3b p = out.at<cv::Vec3b>(y, x);
      if (p[0] > 240 && p[1] > 240 && p[2] > 240) ++white;
      if (p[2] > 200 && p[0] < 80 && p[1] < 80) ++red;
    }
  EXPECT_GT(white, 500);
  EXPECT_GT(red, 500);
}

}  // namespace
}  // namespace fj::core
