// The comparison maths behind `fingerjoint-cli compare-labels` and the compare view, and the CSV
// export.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "io/label_compare.h"
#include "io/label_csv.h"

namespace fj::core {
namespace {

ImageLabels image(long long id, const std::string& name, double fw = 20.0) {
  ImageLabels im;
  im.id = id;
  im.file_name = name;
  im.width = 200;
  im.height = 100;
  if (fw > 0) im.finger_width_px = fw;
  return im;
}

void place(ImageLabels& im, int k, double x, double y, int v = 2) {
  im.keypoints[k].pos = {x, y};
  im.keypoints[k].visibility = v;
}

TEST(LabelCompare, PerPointErrorsInPxAndFingerWidths) {
  ImageLabels a = image(1, "a.png", 20.0), b = image(1, "a.png", 0.0);
  place(a, 4, 10, 10);
  place(b, 4, 13, 14);      // 5 px away
  place(a, 8, 50, 50);      // only in A
  place(b, 12, 60, 60, 1);  // only in B
  const ImageComparison c = compareImages(a, b);
  EXPECT_DOUBLE_EQ(c.finger_width_px, 20.0);
  EXPECT_TRUE(c.points[4].compared());
  EXPECT_DOUBLE_EQ(c.points[4].error_px, 5.0);
  EXPECT_DOUBLE_EQ(c.points[4].error_fw, 0.25);
  EXPECT_FALSE(c.points[8].compared());
  EXPECT_TRUE(c.points[8].in_a);
  EXPECT_TRUE(c.points[12].in_b);
  EXPECT_TRUE(std::isnan(c.points[8].error_px));
  EXPECT_EQ(c.comparedCount(), 1);
  EXPECT_DOUBLE_EQ(c.meanErrorPx(), 5.0);
}

TEST(LabelCompare, DatasetSummaryPerJointAndOverall) {
  CocoDataset a, b;
  a.images = {image(1, "x.png", 10.0), image(2, "y.png", 0.0), image(3, "z.png")};
  b.images = {image(7, "y.png"), image(8, "x.png"), image(9, "w.png")};
  place(a.images[0], 2, 0, 0);
  place(b.images[1], 2, 3, 4);  // x: thumb_mcp 5 px = 0.5 FW
  place(a.images[1], 2, 0, 0);
  place(b.images[0], 2, 0, 10);  // y: 10 px; A has no FW, B has 20 px -> 0.5 FW
  place(a.images[1], 20, 5, 5);  // little_tip only in A
  const LabelComparison c = compareLabels(a, b);
  ASSERT_EQ(c.images.size(), 2u);
  EXPECT_EQ(c.only_in_a, std::vector<std::string>{"z.png"});
  EXPECT_EQ(c.only_in_b, std::vector<std::string>{"w.png"});
  const JointSummary& s = c.joints[2];
  EXPECT_EQ(s.n, 2);
  EXPECT_DOUBLE_EQ(s.mean_px, 7.5);
  EXPECT_DOUBLE_EQ(s.max_px, 10.0);
  EXPECT_EQ(s.worst_image, "y.png");
  EXPECT_EQ(s.n_fw, 2);
  EXPECT_DOUBLE_EQ(s.mean_fw, 0.5);
  EXPECT_EQ(c.joints[20].only_a, 1);
  EXPECT_EQ(c.overall.n, 2);
  EXPECT_EQ(c.overall.only_a, 1);
  EXPECT_TRUE(c.joints[0].empty());

  const std::string table = comparisonTable(c);
  EXPECT_NE(table.find("thumb_mcp"), std::string::npos);
  EXPECT_NE(table.find("little_tip"), std::string::npos);
  EXPECT_EQ(table.find("wrist"), std::string::npos);  // labelled in neither file
  EXPECT_NE(table.find("all"), std::string::npos);
  const auto j = comparisonToJson(c, "A", "B");
  EXPECT_EQ(j["images_compared"], 2);
  EXPECT_EQ(j["joints"][0]["name"], "thumb_mcp");
  EXPECT_DOUBLE_EQ(j["joints"][0]["mean_px"].get<double>(), 7.5);
  EXPECT_TRUE(j["joints"][1]["mean_px"].is_null());  // little_tip: never in both
}

TEST(LabelCompare, MatchesByBaseNameWhenExtensionsDiffer) {
  CocoDataset a, b;
  a.images = {image(1, "Hand_1.jpg")};
  b.images = {image(1, "images/Hand_1.png")};
  const LabelComparison c = compareLabels(a, b);
  EXPECT_EQ(c.images.size(), 1u);
  EXPECT_TRUE(c.only_in_a.empty());
}

TEST(LabelCompare, DetectionToLabels) {
  DetectionResult r;
  r.status = Status::Detected;
  for (Finger f : kAllFingers) {
    FingerResult& fr = r.fingers[idx(f)];
    fr.tip = {{10.f * (idx(f) + 1), 5.f}, 1.f, true};
    fr.pip = {{10.f * (idx(f) + 1), 25.f}, 1.f, true};
    fr.mcp = {{10.f * (idx(f) + 1), 45.f}, 1.f, true};
    fr.dip = {{10.f * (idx(f) + 1), 15.f}, 1.f, f != Finger::Thumb};
  }
  r.finger_width_px = 12.f;
  ASSERT_TRUE(r.hasJoints());
  ImageLabels like = image(4, "h.png", 0.0);
  like.subject_id = "S1";
  const ImageLabels l = labelsFromDetection(r, like);
  EXPECT_EQ(l.file_name, "h.png");
  EXPECT_EQ(*l.subject_id, "S1");
  EXPECT_EQ(l.labelledCount(), 5 * 3 + 4);
  EXPECT_DOUBLE_EQ(l.keypoints[keypointIndex(Finger::Ring, JointKind::Pip)].pos.x, 40.0);
  EXPECT_DOUBLE_EQ(*l.finger_width_px, 12.0);
}

TEST(LabelCompare, ReadsDetectJson) {
  const auto dir = std::filesystem::temp_directory_path() / "fj_label_compare_detect";
  std::filesystem::create_directories(dir);
  const auto file = dir / "det.json";
  writeFileAtomically(file, R"({"version": 1, "images": [
    {"file": "/some/where/Hand_9.jpg", "width": 400, "height": 300, "status": "rejected",
     "finger_width_px": 30.5, "hand": "left",
     "fingers": {"index": {"tip": [1.5, 2.5], "pip": null, "dip": [3, 4], "mcp": [5, 6]}}},
    {"file": "broken.png", "width": null, "height": null, "status": "error", "fingers": {}}]})");
  const CocoDataset ds = loadLabelsOrDetections(file.string());
  ASSERT_EQ(ds.images.size(), 2u);
  EXPECT_EQ(ds.images[0].file_name, "Hand_9.jpg");
  EXPECT_EQ(ds.images[0].labelledCount(), 3);
  EXPECT_DOUBLE_EQ(ds.images[0].keypoints[8].pos.y, 2.5);  // index_tip
  EXPECT_DOUBLE_EQ(*ds.images[0].finger_width_px, 30.5);
  EXPECT_EQ(ds.images[1].labelledCount(), 0);
  writeFileAtomically(file,
                      "{\"version\": 1, \"images\": [{\"file\": \"a\", \"fingers\": "
                      "{\"index\": {\"tip\": \"here\"}}}]}");
  try {
    loadLabelsOrDetections(file.string());
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("index.tip"), std::string::npos) << e.what();
  }
  // What is not a detect document of version 1 is refused with what is wrong.
  auto errorOf = [&](const std::string& text) -> std::string {
    writeFileAtomically(file, text);
    try {
      loadLabelsOrDetections(file.string());
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(errorOf(R"({"version": 2, "images": [{"file": "a"}]})").find("version 2"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 1, "images": [{"file": "a", "fingers": "x"}]})")
                .find("'fingers' must be an object"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 1, "images": [{"file": "a", "fingers": {"index":
                {"tip": [1e308, 2]}}}]})")
                .find("pixel coordinates"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"version": 1, "images": [{"file": "x/a.png"}, {"file": "y/a.png"}]})")
                .find("listed twice"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(LabelCsv, OneRowPerImageAndPoint) {
  CocoDataset ds;
  ds.images = {image(3, "with,comma.png", 25.0)};
  ds.images[0].hand = "left";
  place(ds.images[0], 4, 12.5, 7.25);
  place(ds.images[0], 8, 1, 2, 1);
  ds.images[0].absent[20] = true;
  const std::string csv = labelsToCsv(ds);
  const auto lines = std::count(csv.begin(), csv.end(), '\n');
  EXPECT_EQ(lines, 1 + kHandKeypointCount);
  EXPECT_EQ(csv.rfind("file_name,image_id,subject_id,hand,table,keypoint,x,y,visibility,state,", 0),
            0u);
  EXPECT_NE(csv.find("\"with,comma.png\",3,,left,,thumb_tip,12.5,7.25,2,visible,25,0\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("index_tip,1,2,1,estimated"), std::string::npos);
  EXPECT_NE(csv.find("little_tip,,,0,absent"), std::string::npos);
  EXPECT_NE(csv.find("wrist,,,0,unlabelled"), std::string::npos);
}

}  // namespace
}  // namespace fj::core
