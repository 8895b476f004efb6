// fingerjoint-cli eval end to end, on tiny datasets of drawn hands made in each test.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "detector/image_io.h"
#include "drawn_hand.h"
#include "io/coco.h"
#include "test_util.h"

namespace fj {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

const std::string kCli = FINGERJOINT_CLI;

std::string quote(const fs::path& p) {
  return "'" + p.string() + "'";
}

// images/NNNN.png, backgrounds/NNNN.png and labels.json in the layout of the synthetic generator
// (background relative to the images folder). Image 0002 is flagged as moving; `missing` adds a
// listed image that does not exist.
fs::path makeDataset(const fs::path& dir, int count, bool missing, bool still_sequence = false) {
  fs::create_directories(dir / "images");
  fs::create_directories(dir / "backgrounds");
  core::CocoDataset ds;
  for (int i = 1; i <= count; ++i) {
    test::HandPose pose;
    pose.seed = static_cast<unsigned>(i);
    if (!still_sequence) {
      pose.angle_deg = 12.0 * (i - 2);
      pose.mirror = i % 2 == 0;
      pose.shift = {4.0 * i, -3.0 * i};
    }
    test::DrawnHand h = test::drawHand(pose);
    char name[16];
    std::snprintf(name, sizeof name, "%04d.png", i);
    core::saveImage(dir / "images" / name, h.image);
    core::saveImage(dir / "backgrounds" / name, h.background);
    core::ImageLabels lab = h.labels;
    lab.id = i;
    lab.file_name = name;
    lab.subject_id = i <= 2 ? "s1" : "s2";
    lab.background = std::string("../backgrounds/") + name;
    lab.has_annotation = true;
    if (i == 2)
      lab.extra_image["motion_blur"] = true;
    else
      lab.extra_image["motion_blur"] = false;
    ds.images.push_back(lab);
  }
  if (missing) {
    core::ImageLabels lab = ds.images.front();
    lab.id = 99;
    lab.file_name = "9999.png";
    lab.background = "../backgrounds/0001.png";
    ds.images.push_back(lab);
  }
  ds.save(dir / "labels.json");
  return dir / "labels.json";
}

json readJson(const fs::path& p) {
  return json::parse(test::slurp(p));
}

TEST(CliEval, EndToEndOnDrawnHands) {
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "set", 4, true);
  // Boxes for all four images plus one image the labels do not list.
  json boxes = json::object();
  const core::CocoDataset ds = core::CocoDataset::load(labels);
  for (const auto& im : ds.images) {
    if (im.file_name == "9999.png") continue;
    json b = json::array();
    for (core::Finger f : core::kAllFingers) {
      const auto& t = im.keypoints[core::keypointIndex(f, core::JointKind::Tip)].pos;
      b.push_back(json::array({t.x - 12, t.y - 12, 24, 24}));
    }
    boxes[im.file_name] = b;
  }
  fs::copy_file(tmp / "set" / "images" / "0001.png", tmp / "set" / "images" / "extra.png");
  boxes["extra.png"] = boxes["0001.png"];
  test::spit(tmp / "boxes.json", boxes.dump());
  const fs::path report = tmp / "report";
  const auto r = test::run(kCli + " eval --labels " + quote(labels) + " --boxes " +
                               quote(tmp / "boxes.json") + " --backgrounds " +
                               quote(tmp / "set" / "backgrounds") + " --report " + quote(report),
                           tmp.path());
  // The missing image makes it exit 1 (some inputs failed), and it is named.
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("9999.png"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("XDG_RUNTIME_DIR"), std::string::npos) << r.err;
  for (const char* f : {"report.json", "per_joint.csv", "report.md", "cumulative_px.png",
                        "cumulative_fw.png", "cumulative_by_kind_fw.png", "hist_w_px.png",
                        "hist_h_px.png", "hist_w_fw.png", "hist_h_fw.png"})
    EXPECT_TRUE(fs::exists(report / f)) << f;
  const json j = readJson(report / "report.json");
  EXPECT_EQ(j["counts"]["images_listed"], 6);  // 5 labelled + the boxes-only image
  EXPECT_EQ(j["counts"]["missing"], 1);
  EXPECT_EQ(j["counts"]["evaluated"], 5);
  EXPECT_EQ(j["problems"].size(), 1u);
  EXPECT_EQ(j["boxes"]["images"], 5);
  EXPECT_EQ(j["timing_ms"]["moving"]["frames"], 1);
  EXPECT_TRUE(j["splits"].contains("flag:motion_blur"));
  EXPECT_EQ(j["splits"]["subject"].size(), 2u);
  for (const auto& im : j["images"]) {
    if (im["file"] == "9999.png" || im["file"] == "extra.png") continue;
    EXPECT_EQ(im["background_source"], "label_field") << im["file"];
    EXPECT_EQ(im["points"].size(), 23u)
        << im["file"];  // every joint and the four gaps are labelled
  }
  const int accepted = j["counts"]["accepted"];
  std::cout << "drawn hands: " << accepted << " of 5 accepted, within 0.5 FW "
            << j["overall"]["d"]["within_0_5fw"].dump() << "\n";
  // Every accepted labelled frame gets an overlay (there are fewer than ten).
  int overlays = 0;
  for (const auto& w : j["worst"])
    if (!w["overlay"].is_null()) {
      ++overlays;
      EXPECT_TRUE(fs::exists(report / w["overlay"].get<std::string>()));
    }
  EXPECT_EQ(static_cast<std::size_t>(overlays), j["worst"].size());
  const std::string header = test::slurp(report / "per_joint.csv").substr(0, 60);
  EXPECT_EQ(header.rfind("joint,kind,finger,labelled,detected,detection_rate,", 0), 0u) << header;
  EXPECT_NE(test::slurp(report / "report.md").find("![cumulative_px.png](cumulative_px.png)"),
            std::string::npos);
}

TEST(CliEval, GlobalBackgroundNoVerifyAndNoPlots) {
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "set", 1, false);
  const auto r = test::run(kCli + " eval --labels " + quote(labels) + " --images " +
                               quote(tmp / "set" / "images") + " --background " +
                               quote(tmp / "set" / "backgrounds" / "0001.png") +
                               " --no-verify --no-plots --report " + quote(tmp / "r"),
                           tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = readJson(tmp / "r" / "report.json");
  EXPECT_EQ(j["inputs"]["verification"], false);
  EXPECT_EQ(j["verification"]["enabled"], false);
  EXPECT_EQ(j["images"][0]["background_source"], "global");
  EXPECT_TRUE(j["plots"].empty());
  EXPECT_FALSE(fs::exists(tmp / "r" / "cumulative_px.png"));
  EXPECT_NE(r.out.find("evaluated 1 of 1 images"), std::string::npos) << r.out;
}

TEST(CliEval, ASecondRunInTheSameFolderLeavesNothingOfTheFirst) {
  // The plots and overlays the first run recorded go; a file of the user's stays.
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "set", 2, false);
  const std::string eval =
      kCli + " eval --labels " + quote(labels) + " --report " + quote(tmp / "r");
  ASSERT_EQ(test::run(eval + " --worst 1", tmp.path()).exit_code, 0);
  const json first = readJson(tmp / "r" / "report.json");
  ASSERT_FALSE(first["plots"].empty());
  ASSERT_FALSE(first["worst"].empty());
  test::spit(tmp / "r" / "notes.txt", "mine");
  // A run that fails leaves the earlier report whole.
  EXPECT_EQ(test::run(kCli + " eval --labels " + quote(tmp / "typo.json") + " --report " +
                          quote(tmp / "r"),
                      tmp.path())
                .exit_code,
            2);
  for (const auto& p : first["plots"])
    EXPECT_TRUE(fs::exists(tmp / "r" / p.get<std::string>())) << p;
  const auto r = test::run(eval + " --no-plots --worst 0", tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& p : first["plots"])
    EXPECT_FALSE(fs::exists(tmp / "r" / p.get<std::string>())) << p;
  EXPECT_FALSE(fs::exists(tmp / "r" / first["worst"][0]["overlay"].get<std::string>()));
  EXPECT_TRUE(fs::exists(tmp / "r" / "notes.txt"));
}

TEST(CliEval, AnEarlierReportRemovesNothingOutsideItsFolder) {
  // A report.json naming files beyond its plots and overlays, and a worst/ that is a link to
  // another folder: nothing of that is removed.
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "set", 1, false);
  fs::create_directories(tmp / "outside");
  fs::create_directories(tmp / "r");
  test::spit(tmp / "outside" / "01_keep.png", "x");
  test::spit(tmp / "r" / "notes.txt", "mine");
  test::spit(tmp / "keep.png", "x");
  fs::create_directory_symlink(tmp / "outside", tmp / "r" / "worst");
  test::spit(tmp / "r" / "report.json",
             R"({"generator": "fingerjoint-cli eval", "plots": ["notes.txt", "../keep.png"],
                 "worst": [{"overlay": "worst/01_keep.png"}]})");
  const auto r = test::run(kCli + " eval --no-plots --worst 0 --labels " + quote(labels) +
                               " --report " + quote(tmp / "r"),
                           tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp / "outside" / "01_keep.png"));
  EXPECT_TRUE(fs::exists(tmp / "r" / "notes.txt"));
  EXPECT_TRUE(fs::exists(tmp / "keep.png"));
}

TEST(CliEval, ABadBackgroundNamesTheImage) {
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "set", 1, false);
  test::spit(tmp / "set" / "backgrounds" / "0001.png", "not a png");
  const auto r = test::run(
      kCli + " eval --no-plots --labels " + quote(labels) + " --report " + quote(tmp / "r"),
      tmp.path());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("0001.png: its background"), std::string::npos) << r.err;
}

// --split-by: any per-image field of the labels (here the annotators, an array) splits the results,
// each split with its per-kind figures; a misspelt field or one that is no category is refused.
TEST(CliEval, SplitByALabelField) {
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "set", 3, false);
  json l = readJson(labels);
  l["images"][0]["annotators"] = json::array({"A", "B"});
  l["images"][1]["annotators"] = json::array({"A", "B"});
  l["images"][2]["annotators"] = json::array({"C|D\nE"});  // a cell's and a row's end in a value
  l["images"][2]["pass"] = 2;
  l["annotations"][0]["reviewed"] = true;  // a boolean of an annotation is no image flag
  test::spit(labels, l.dump());
  const std::string base = kCli + " eval --no-plots --labels " + quote(labels) + " --report ";
  const auto r =
      test::run(base + quote(tmp / "r") +
                    " --split-by annotators --split-by pass --split-by hand --split-by reviewed",
                tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = readJson(tmp / "r" / "report.json");
  ASSERT_TRUE(j["splits"].contains("field:annotators")) << j["splits"].dump();
  const json& a = j["splits"]["field:annotators"];
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0]["value"], "A+B");
  EXPECT_EQ(a[0]["images"], 2);
  EXPECT_EQ(a[1]["value"], "C|D\nE");
  EXPECT_EQ(a[1]["images"], 1);
  // Every joint and gap of the drawn hands is labelled: the kinds are there, with their counts.
  for (const char* kind : {"mcp", "pip", "tip", "gap"})
    ASSERT_TRUE(a[0]["per_kind"].contains(kind)) << kind;
  EXPECT_EQ(a[0]["per_kind"]["gap"]["labelled"], 8);  // 4 gaps in each of 2 images
  EXPECT_EQ(a[1]["per_kind"]["mcp"]["labelled"], 5);
  // A number splits too, only the images that have it.
  ASSERT_TRUE(j["splits"].contains("field:pass"));
  EXPECT_EQ(j["splits"]["field:pass"].size(), 1u);
  EXPECT_EQ(j["splits"]["field:pass"][0]["value"], "2");
  ASSERT_TRUE(j["splits"].contains("field:reviewed"));
  EXPECT_EQ(j["splits"]["field:reviewed"][0]["value"], "true");
  // hand is split anyway: no second split.
  EXPECT_FALSE(j["splits"].contains("field:hand"));
  const std::string md = test::slurp(tmp / "r" / "report.md");
  EXPECT_NE(md.find("| field:annotators = A+B | 2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| field:annotators = C\\|D E | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("gap <= 0.5 FW"), std::string::npos);

  auto refused = test::run(base + quote(tmp / "r2") + " --split-by anotators", tmp.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("split field anotators: no image of"), std::string::npos)
      << refused.err;
  refused = test::run(base + quote(tmp / "r2") + " --split-by gaps", tmp.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("not a category"), std::string::npos) << refused.err;
  l["images"][1]["annotators"] = json{{"first", "A"}};
  test::spit(labels, l.dump());
  refused = test::run(base + quote(tmp / "r2") + " --split-by annotators", tmp.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("image 0002.png has an object there"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(tmp / "r2" / "report.json"));
}

TEST(CliEval, SequenceJitter) {
  test::TempFolder tmp;
  const fs::path labels = makeDataset(tmp / "seq", 4, false, true);
  const auto r = test::run(kCli + " eval --sequence --no-plots --labels " + quote(labels) +
                               " --report " + quote(tmp / "r"),
                           tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(tmp / "r" / "jitter.csv"));
  const json j = readJson(tmp / "r" / "report.json");
  ASSERT_FALSE(j["jitter"].is_null());
  EXPECT_EQ(j["jitter"]["frames"], 4);
  EXPECT_EQ(j["inputs"]["sequence"], true);
  // Same hand, only the noise differs: whatever is detected barely moves.
  for (const auto& p : j["jitter"]["points"]) {
    if (p["sd_px"].is_null()) continue;
    EXPECT_LT(p["sd_px"].get<double>(), 5.0) << p.dump();
  }
  EXPECT_NE(test::slurp(tmp / "r" / "report.md").find("## Jitter"), std::string::npos);

  // A labels file can say it is a sequence itself; frames not fully inside count as moving.
  json l = readJson(labels);
  l["info"]["sequence"] = true;
  for (auto& im : l["images"]) im.erase("motion_blur");
  l["images"][3]["fully_inside"] = false;
  test::spit(labels, l.dump());
  const auto r2 = test::run(
      kCli + " eval --no-plots --labels " + quote(labels) + " --report " + quote(tmp / "r2"),
      tmp.path());
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const json j2 = readJson(tmp / "r2" / "report.json");
  EXPECT_FALSE(j2["jitter"].is_null());
  EXPECT_EQ(j2["timing_ms"]["moving"]["frames"], 1);
  EXPECT_TRUE(j2["splits"].contains("flag:fully_inside"));
}

// Bad inputs: one clear line on stderr naming the problem, exit code 2.
class CliEvalErrors : public ::testing::Test {
 protected:
  test::CommandResult evalWith(const std::string& labels_text) {
    test::spit(tmp / "labels.json", labels_text);
    return test::run(
        kCli + " eval --labels " + quote(tmp / "labels.json") + " --report " + quote(tmp / "r"),
        tmp.path());
  }
  test::TempFolder tmp;
};

TEST_F(CliEvalErrors, InvalidJsonNamesTheFile) {
  const auto r = evalWith("{\"images\": [");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((tmp / "labels.json").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not valid JSON"), std::string::npos) << r.err;
}

TEST_F(CliEvalErrors, BadFieldNamesImageAndField) {
  json j = {{"images",
             json::array({json{{"id", 1}, {"file_name", "a.png"}, {"width", 40}, {"height", 30}}})},
            {"annotations",
             json::array({json{{"id", 1}, {"image_id", 1}, {"keypoints", json::array()}}})}};
  std::vector<double> kp(63, 0.0);
  kp[3 * 8 + 2] = 3;  // index_tip visibility 3
  j["annotations"][0]["keypoints"] = kp;
  const auto r = evalWith(j.dump());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("image 'a.png' keypoint index_tip"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("visibility"), std::string::npos) << r.err;
  // One line.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(CliEvalErrors, MissingLabelsFileAndFolders) {
  auto r = test::run(
      kCli + " eval --labels " + quote(tmp / "nope.json") + " --report " + quote(tmp / "r"),
      tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.json: no such file"), std::string::npos) << r.err;
  test::spit(tmp / "l.json",
             R"({"images": [{"id": 1, "file_name": "a.png", "width": 40, "height": 30}]})");
  r = test::run(kCli + " eval --labels " + quote(tmp / "l.json") + " --images " +
                    quote(tmp / "none") + " --report " + quote(tmp / "r"),
                tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("images folder does not exist"), std::string::npos) << r.err;
  r = test::run(kCli + " eval --labels " + quote(tmp / "l.json") + " --boxes " +
                    quote(tmp / "l.json") + " --report " + quote(tmp / "r"),
                tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("image 'images' box 0: must be [x, y, w, h]"), std::string::npos) << r.err;
  r = test::run(kCli + " eval --report " + quote(tmp / "r"), tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--labels"), std::string::npos) << r.err;
}

TEST_F(CliEvalErrors, EmptyDatasetAndUnwritableReport) {
  auto r = evalWith(R"({"images": []})");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("lists no images"), std::string::npos) << r.err;
  test::spit(tmp / "l.json",
             R"({"images": [{"id": 1, "file_name": "a.png", "width": 40, "height": 30}]})");
  test::spit(tmp / "blocker", "x");
  r = test::run(kCli + " eval --labels " + quote(tmp / "l.json") + " --report " +
                    quote(tmp / "blocker" / "r"),
                tmp.path());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find((tmp / "blocker" / "r").string()), std::string::npos) << r.err;
}

TEST_F(CliEvalErrors, UnreadableAndWrongSizeImagesAreCountedNotFatal) {
  fs::create_directories(tmp / "images");
  test::spit(tmp / "images" / "bad.png", "not a png");
  core::saveImage(tmp / "images" / "small.png", cv::Mat(40, 48, CV_8UC3, cv::Scalar(0, 0, 0)));
  test::spit(tmp / "l.json",
             R"({"images": [{"id": 1, "file_name": "bad.png", "width": 40, "height": 30},
                                            {"id": 2, "file_name": "small.png", "width": 400, "height": 300}]})");
  const auto r = test::run(
      kCli + " eval --no-plots --labels " + quote(tmp / "l.json") + " --report " + quote(tmp / "r"),
      tmp.path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const json j = readJson(tmp / "r" / "report.json");
  EXPECT_EQ(j["counts"]["errors"], 2);
  EXPECT_NE(j["problems"].dump().find("labels say 400x300"), std::string::npos)
      << j["problems"].dump();
}

}  // namespace
}  // namespace fj

namespace fj {
namespace {

// The foundation issue's synthetic set (200 frames, seed 11, both tables), end to end through the
// CLI with verification off, as the README's command runs it. The issue's target (99 % of MCPs and
// PIPs within 0.5 FW) is NOT met and not claimed here: this guards the measured level against
// regressions. Measured: MCP 92.9 %, PIP 96.9 % of 985 detected fingers; dark table MCP 92.9 %,
// PIP 96.6 %; light table MCP 92.9 %, PIP 97.1 %; the hand's side right on all 197 hands. When the
// crease evidence still took a step (a bright nail's edge) for half a crease, MCP 89.4 % and PIP
// 94.5 %. With the earlier chromaticity threshold, 0.055, the light table gave MCP 80.8 %, PIP
// 86.3 %, and before the shadow test PIP 75.6 %; before the thumb-end decision weighed the angles
// at the palm centre twice, 4 of 196 hands with the thumb placed as the labels have it were taken
// for the other side (their thumbs lying close along the index) and the dark table's PIPs fell to
// 90.8 %: the floors catch all four.
TEST(CliEval, SyntheticAccuracyDoesNotFallBelowItsMeasuredLevel) {
  test::TempFolder tmp;
  const auto synth = test::run(
      kCli + " synth --count 200 --seed 11 --table mixed --out " + quote(tmp / "s200"), tmp.path());
  ASSERT_EQ(synth.exit_code, 0) << synth.err;
  const auto r =
      test::run(kCli + " eval --no-verify --no-plots --worst 0 --labels " +
                    quote(tmp / "s200" / "labels.json") + " --report " + quote(tmp / "r"),
                tmp.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = readJson(tmp / "r" / "report.json");
  auto share = [](const json& per_kind, const std::string& kind) {
    for (const json& k : per_kind)
      if (k["name"] == kind) return k["d"]["within_0_5fw"].get<double>();
    return -1.0;
  };
  for (const json& k : j["per_kind"]) {
    if (k["name"] == "pip") {
      EXPECT_GE(k["detected"].get<int>(), 960);
    }
  }
  EXPECT_GE(share(j["per_kind"], "mcp"), 0.91);
  EXPECT_GE(share(j["per_kind"], "pip"), 0.95);
  EXPECT_GE(j["handedness"]["share_correct"].get<double>(), 0.99);
  ASSERT_EQ(j["splits"]["table"].size(), 2u);
  for (const json& t : j["splits"]["table"]) {
    EXPECT_GE(t["per_kind"]["mcp"]["d"]["within_0_5fw"].get<double>(), 0.91) << t["value"];
    EXPECT_GE(t["per_kind"]["pip"]["d"]["within_0_5fw"].get<double>(), 0.95) << t["value"];
  }
}

}  // namespace
}  // namespace fj
