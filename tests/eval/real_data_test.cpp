// fingerjoint-cli eval on the real labelled photos of ../shared/data (FJ_DATA_DIR), when present.
// Checks that the reports are complete; prints the key numbers but asserts no accuracy: the
// detector is being improved and this is how it is measured.
#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "test_util.h"

namespace fj {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

fs::path dataDir() {
  if (const char* env = std::getenv("FJ_DATA_DIR")) return env;
  return FJ_DATA_DIR;
}

void evaluateSet(const std::string& name, bool per_subject_backgrounds) {
  const fs::path set = dataDir() / name;
  if (!fs::exists(set / "labels.json"))
    GTEST_SKIP() << "real photos not found: " << set
                 << " (set FJ_DATA_DIR or the CMake cache variable FJ_DATA_DIR)";
  test::TempFolder tmp;
  const fs::path report = tmp / "report";
  std::string cmd = std::string(FINGERJOINT_CLI) + " eval --labels '" +
                    (set / "labels.json").string() + "' --boxes '" + (set / "boxes.json").string() +
                    "' --subjects '" + (set / "HandInfo.csv").string() + "'";
  if (per_subject_backgrounds) cmd += " --backgrounds '" + (set / "backgrounds").string() + "'";
  cmd += " --report '" + report.string() + "'";
  const auto r = test::run(cmd, tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;

  for (const char* f : {"report.json", "per_joint.csv", "report.md", "cumulative_px.png",
                        "cumulative_fw.png", "cumulative_by_kind_fw.png", "hist_w_px.png",
                        "hist_h_px.png", "hist_w_fw.png", "hist_h_fw.png"})
    EXPECT_TRUE(fs::exists(report / f)) << f;
  const json j = json::parse(test::slurp(report / "report.json"));
  const json boxes = json::parse(test::slurp(set / "boxes.json"));
  const json labels = json::parse(test::slurp(set / "labels.json"));
  EXPECT_EQ(j["counts"]["labelled_images"], labels["images"].size());
  EXPECT_EQ(j["counts"]["images_listed"], boxes.size());  // every labelled image is in boxes.json
  EXPECT_EQ(j["counts"]["evaluated"], boxes.size());
  EXPECT_EQ(j["counts"]["missing"], 0);
  EXPECT_EQ(j["counts"]["errors"], 0);
  EXPECT_EQ(j["boxes"]["images"], boxes.size());
  EXPECT_EQ(j["per_joint"].size(), 19u);  // 5 MCP, 5 PIP/IP, 5 tips, 4 gaps (no DIPs labelled)
  EXPECT_EQ(j["plots"].size(), 7u);
  EXPECT_TRUE(j["splits"].contains("subject"));
  EXPECT_TRUE(j["splits"].contains("hand"));
  EXPECT_TRUE(j["splits"].contains("table"));
  if (per_subject_backgrounds) {
    for (const auto& im : j["images"])
      EXPECT_NE(im["background_source"], "estimated") << im["file"];
  }
  const int worst = static_cast<int>(j["worst"].size());
  EXPECT_EQ(worst, std::min(10, j["counts"]["accepted"].get<int>()));
  for (const auto& w : j["worst"])
    EXPECT_TRUE(fs::exists(report / w["overlay"].get<std::string>()));

  const json& d = j["overall"]["d"];
  std::cout << name << ": " << j["counts"]["accepted"] << " of " << j["counts"]["evaluated"]
            << " images accepted; labelled points detected " << j["overall"]["detected"] << " of "
            << j["overall"]["labelled"] << "; within 0.25 FW " << d["within_0_25fw"] << ", 0.5 FW "
            << d["within_0_5fw"] << ", 30 px " << d["within_30px"] << "; d median "
            << d["median_abs_fw"] << " FW; tips in boxes " << j["boxes"]["share_of_detected"]
            << "; verification precision " << j["verification"]["precision"] << " recall "
            << j["verification"]["recall"] << "; total "
            << j["timing_ms"]["accepted"]["total"]["mean"] << " ms per accepted frame\n";
}

TEST(RealData, Dorsal11kWhiteTable) {
  evaluateSet("11k_dorsal", false);
}

TEST(RealData, Dorsal11kDarkTableWithBackgrounds) {
  evaluateSet("11k_dorsal_darktable", true);
}

}  // namespace
}  // namespace fj
