#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "detector/atomic_file.h"
#include "detector/errors.h"
#include "io/coco.h"

namespace fj::core {
namespace {

using json = nlohmann::ordered_json;

json minimalFile() {
  json kp = json::array();
  for (int i = 0; i < kHandKeypointCount; ++i) {
    kp.push_back(10.0 + i);
    kp.push_back(20.0 + i);
    kp.push_back(i % 3);
  }
  return json{
      {"info", {{"description", "test"}, {"tool", "other-tool"}}},
      {"images", json::array({json{{"id", 7},
                                   {"file_name", "a.png"},
                                   {"width", 64},
                                   {"height", 48},
                                   {"hand", "left"},
                                   {"finger_width_px", 9.5},
                                   {"gaps", {{"index_middle", {30, 31, 2}}}},
                                   {"vendor_field", {{"nested", true}}}}})},
      {"annotations", json::array({json{{"id", 3},
                                        {"image_id", 7},
                                        {"category_id", 1},
                                        {"keypoints", kp},
                                        {"num_keypoints", 14},
                                        {"attributes", {{"annotator", "X"}}}}})},
      {"categories",
       json::array(
           {json{{"id", 1},
                 {"name", "hand"},
                 {"keypoints",
                  json::array({"wrist",      "thumb_cmc",  "thumb_mcp",  "thumb_ip",   "thumb_tip",
                               "index_mcp",  "index_pip",  "index_dip",  "index_tip",  "middle_mcp",
                               "middle_pip", "middle_dip", "middle_tip", "ring_mcp",   "ring_pip",
                               "ring_dip",   "ring_tip",   "little_mcp", "little_pip", "little_dip",
                               "little_tip"})}}})}};
}

std::string messageOf(const json& j) {
  try {
    CocoDataset::fromJson(j.dump(), "labels.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidLabels);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << j.dump().substr(0, 200);
  return {};
}

TEST(Coco, LayoutIndices) {
  EXPECT_EQ(keypointIndex(Finger::Thumb, JointKind::Pip), 3);
  EXPECT_EQ(keypointIndex(Finger::Thumb, JointKind::Dip), -1);
  EXPECT_EQ(keypointIndex(Finger::Index, JointKind::Mcp), 5);
  EXPECT_EQ(keypointIndex(Finger::Little, JointKind::Tip), 20);
  EXPECT_EQ(keypointName(keypointIndex(Finger::Ring, JointKind::Dip)), "ring_dip");
}

TEST(Coco, ParsesKnownAndKeepsUnknownFields) {
  const CocoDataset ds = CocoDataset::fromJson(minimalFile().dump(), "t");
  ASSERT_EQ(ds.images.size(), 1u);
  const ImageLabels& im = ds.images[0];
  EXPECT_EQ(im.file_name, "a.png");
  EXPECT_EQ(*im.hand, "left");
  EXPECT_DOUBLE_EQ(*im.finger_width_px, 9.5);
  EXPECT_EQ(im.gaps[1].visibility, 2);
  EXPECT_DOUBLE_EQ(im.keypoints[20].pos.x, 30.0);
  EXPECT_EQ(im.keypoints[3].visibility, 0);
  EXPECT_TRUE(im.extra_image.contains("vendor_field"));
  EXPECT_TRUE(im.extra_annotation.contains("attributes"));
}

TEST(Coco, RoundTripKeepsEverything) {
  const CocoDataset ds = CocoDataset::fromJson(minimalFile().dump(), "t");
  const json back = json::parse(ds.toJson());
  EXPECT_EQ(back["info"]["tool"], "other-tool");
  EXPECT_EQ(back["images"][0]["vendor_field"]["nested"], true);
  EXPECT_EQ(back["annotations"][0]["attributes"]["annotator"], "X");
  EXPECT_EQ(back["annotations"][0]["id"], 3);
  const CocoDataset again = CocoDataset::fromJson(back.dump(), "t2");
  EXPECT_EQ(again.toJson(), ds.toJson());
}

TEST(Coco, KeypointsMappedByNameWhenReordered) {
  json j = minimalFile();
  auto& names = j["categories"][0]["keypoints"];
  std::swap(names[0], names[20]);  // file lists little_tip first
  const CocoDataset ds = CocoDataset::fromJson(j.dump(), "t");
  EXPECT_DOUBLE_EQ(ds.images[0].keypoints[20].pos.x, 10.0);  // first triple is little_tip now
  EXPECT_DOUBLE_EQ(ds.images[0].keypoints[0].pos.x, 30.0);
}

TEST(Coco, BadFilesNameTheProblem) {
  EXPECT_NE(messageOf(json::array()).find("JSON object"), std::string::npos);
  EXPECT_NE(messageOf(json{{"annotations", json::array()}}).find("images"), std::string::npos);
  {
    json j = minimalFile();
    j["images"][0].erase("width");
    EXPECT_NE(messageOf(j).find("a.png"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["annotations"][0]["keypoints"].erase(0);
    EXPECT_NE(messageOf(j).find("keypoints"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["annotations"][0]["keypoints"][2] = 5;
    EXPECT_NE(messageOf(j).find("visibility"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["annotations"][0]["keypoints"][3] = 500.0;  // thumb_cmc x outside a 64 px wide image
    j["annotations"][0]["keypoints"][5] = 2;
    EXPECT_NE(messageOf(j).find("thumb_cmc"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["annotations"][0]["image_id"] = 99;
    EXPECT_NE(messageOf(j).find("99"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["images"][0]["hand"] = "middle";
    EXPECT_NE(messageOf(j).find("hand"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["categories"][0]["keypoints"][4] = "nose";
    EXPECT_NE(messageOf(j).find("nose"), std::string::npos);
  }
  EXPECT_THROW(CocoDataset::fromJson("{\"images\": [", "trunc.json"), Error);
  // Numbers too wide for the fields are refused, not wrapped round into other numbers.
  {
    json j = minimalFile();
    j["images"][0]["width"] = 4294967297LL;
    EXPECT_NE(messageOf(j).find("at most 16384 px"), std::string::npos) << messageOf(j);
  }
  {
    json j = minimalFile();
    j["images"][0]["id"] = 18446744073709551615ULL;
    EXPECT_NE(messageOf(j).find("63 bits"), std::string::npos) << messageOf(j);
  }
  {
    json j = minimalFile();
    j["annotations"][0]["category_id"] = "1";
    EXPECT_NE(messageOf(j).find("category_id must be an integer"), std::string::npos);
    j["annotations"][0]["category_id"] = 1.9;  // not read as 1
    EXPECT_NE(messageOf(j).find("category_id must be an integer"), std::string::npos);
  }
}

TEST(Coco, LabellingFieldsRoundTrip) {
  CocoDataset ds = CocoDataset::fromJson(minimalFile().dump(), "t");
  ImageLabels& im = ds.images[0];
  im.notes = "ring on the middle finger";
  im.flagged = true;
  im.finger_width_line = std::array<cv::Point2d, 2>{cv::Point2d(1.5, 2.25), cv::Point2d(11.0, 3.0)};
  im.keypoints[7].visibility = 0;  // index_dip
  im.absent[7] = true;
  const json j = json::parse(ds.toJson());
  EXPECT_EQ(j["images"][0]["notes"], "ring on the middle finger");
  EXPECT_EQ(j["images"][0]["flagged"], true);
  EXPECT_EQ(j["images"][0]["finger_width_line"][1][0], 11.0);
  EXPECT_EQ(j["annotations"][0]["absent_keypoints"], json::array({"index_dip"}));
  const CocoDataset back = CocoDataset::fromJson(ds.toJson(), "t2");
  EXPECT_EQ(*back.images[0].notes, *im.notes);
  EXPECT_TRUE(back.images[0].flagged);
  ASSERT_TRUE(back.images[0].finger_width_line);
  EXPECT_DOUBLE_EQ((*back.images[0].finger_width_line)[0].y, 2.25);
  EXPECT_TRUE(back.images[0].absent[7]);
  EXPECT_EQ(back.images[0].absentCount(), 1);
  EXPECT_EQ(back.toJson(), ds.toJson());
  // Not flagged: no field at all (other tools see nothing new).
  ds.images[0].flagged = false;
  EXPECT_FALSE(json::parse(ds.toJson())["images"][0].contains("flagged"));
}

TEST(Coco, AbsentKeypointsAreValidated) {
  {
    json j = minimalFile();
    j["annotations"][0]["absent_keypoints"] = json::array({"sixth_finger"});
    EXPECT_NE(messageOf(j).find("sixth_finger"), std::string::npos);
  }
  {
    json j = minimalFile();  // little_tip (index 20) is labelled with visibility 2
    j["annotations"][0]["absent_keypoints"] = json::array({"little_tip"});
    EXPECT_NE(messageOf(j).find("little_tip"), std::string::npos);
  }
  {
    json j = minimalFile();
    j["images"][0]["flagged"] = "yes";
    EXPECT_NE(messageOf(j).find("flagged"), std::string::npos);
  }
}

TEST(Coco, WritesTheSectionsCocoToolsExpect) {
  json in = minimalFile();
  in.erase("info");
  in["categories"][0]["skeleton"] = json::array({json::array({0, 1})});  // a 0-based skeleton
  CocoDataset ds = CocoDataset::fromJson(in.dump(), "t");
  ImageLabels empty;
  empty.id = 8;
  empty.file_name = "b.png";
  empty.width = empty.height = 32;
  empty.has_annotation = true;
  ds.images.push_back(empty);
  const json j = json::parse(ds.toJson());
  for (const char* key : {"info", "licenses", "images", "annotations", "categories"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["categories"][0]["supercategory"], "hand");
  const json& sk = j["categories"][0]["skeleton"];
  ASSERT_EQ(sk.size(), handSkeleton().size());
  for (const auto& edge : sk) {  // 1-based: COCO's convention
    EXPECT_GE(edge[0].get<int>(), 1);
    EXPECT_LE(edge[1].get<int>(), kHandKeypointCount);
  }
  EXPECT_EQ(sk[0], json::array({1, 2}));
  for (const auto& a : j["annotations"]) {
    EXPECT_TRUE(a.contains("bbox"));
    EXPECT_TRUE(a.contains("area"));
  }
}

TEST(Coco, RealLabelsRoundTrip) {
  const std::filesystem::path file =
      std::filesystem::path(FJ_DATA_DIR) / "11k_dorsal" / "labels.json";
  if (!std::filesystem::exists(file))
    GTEST_SKIP() << "real data not found at " << file << " (set FJ_DATA_DIR)";
  const CocoDataset ds = CocoDataset::load(file);
  ASSERT_GT(ds.images.size(), 10u);
  const json original = json::parse(readFile(file.string()));
  const json written = json::parse(ds.toJson());
  ASSERT_EQ(written["images"].size(), original["images"].size());
  for (std::size_t i = 0; i < original["images"].size(); ++i)
    for (auto it = original["images"][i].begin(); it != original["images"][i].end(); ++it)
      EXPECT_TRUE(written["images"][i].contains(it.key())) << it.key();
  for (std::size_t i = 0; i < original["annotations"].size(); ++i) {
    for (auto it = original["annotations"][i].begin(); it != original["annotations"][i].end(); ++it)
      EXPECT_TRUE(written["annotations"][i].contains(it.key())) << it.key();
    EXPECT_EQ(written["annotations"][i]["keypoints"], original["annotations"][i]["keypoints"]);
  }
}

}  // namespace
}  // namespace fj::core
