// fingerjoint-cli compare-labels against the real executable: the table, the JSON, bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_util.h"

namespace fj::test {
namespace {

using nlohmann::json;

const std::string kCli = FJ_CLI;

json labelsFile(double dx) {
  json kp = json::array();
  for (int i = 0; i < 21; ++i) {
    const bool labelled = i >= 2;
    kp.push_back(labelled ? 10.0 + i + dx : 0.0);
    kp.push_back(labelled ? 20.0 : 0.0);
    kp.push_back(labelled ? 2 : 0);
  }
  return json{
      {"images", json::array({json{{"id", 1},
                                   {"file_name", "a.png"},
                                   {"width", 64},
                                   {"height", 48},
                                   {"finger_width_px", 10.0}}})},
      {"annotations",
       json::array({json{{"id", 1}, {"image_id", 1}, {"category_id", 1}, {"keypoints", kp}}})}};
}

TEST(CliCompareLabels, TableAndJson) {
  TempDir dir;
  writeBytes(dir / "a.json", labelsFile(0).dump());
  writeBytes(dir / "b.json", labelsFile(2).dump());
  const auto r = run(kCli + " compare-labels " + quote(dir / "a.json") + " " +
                     quote(dir / "b.json") + " --json " + quote(dir / "out.json"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 images in both"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("thumb_mcp"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("all"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2.00"), std::string::npos) << r.output;   // 2 px
  EXPECT_NE(r.output.find("0.200"), std::string::npos) << r.output;  // 0.2 FW
  std::ifstream in(dir / "out.json");
  const json j = json::parse(in);
  EXPECT_EQ(j["images_compared"], 1);
  EXPECT_EQ(j["overall"]["n"], 19);
  EXPECT_DOUBLE_EQ(j["overall"]["max_fw"].get<double>(), 0.2);
}

TEST(CliCompareLabels, DamagedFileIsOneClearLine) {
  TempDir dir;
  writeBytes(dir / "a.json", labelsFile(0).dump());
  writeBytes(dir / "b.json", "{\"images\": [");
  const auto r =
      run(kCli + " compare-labels " + quote(dir / "a.json") + " " + quote(dir / "b.json"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("b.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("not valid JSON"), std::string::npos) << r.output;
}

TEST(CliCompareLabels, NothingInCommon) {
  TempDir dir;
  json b = labelsFile(0);
  b["images"][0]["file_name"] = "other.png";
  writeBytes(dir / "a.json", labelsFile(0).dump());
  writeBytes(dir / "b.json", b.dump());
  const auto r =
      run(kCli + " compare-labels " + quote(dir / "a.json") + " " + quote(dir / "b.json"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("no image in common"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fj::test
