#include "eval/inputs.h"

#include <gtest/gtest.h>

#include "detector/errors.h"
#include "test_util.h"

namespace fj::core {
namespace {

std::string boxesError(const std::string& text) {
  try {
    FingertipBoxes::fromJson(text, "boxes.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidLabels);
    return e.what();
  }
  ADD_FAILURE() << "no error for " << text;
  return {};
}

TEST(FingertipBoxes, ReadsInFileOrder) {
  const FingertipBoxes b = FingertipBoxes::fromJson(
      R"({"b.png": [[1, 2, 3, 4], [5, 6, 7, 8]], "a.png": []})", "boxes.json");
  ASSERT_EQ(b.files.size(), 2u);
  EXPECT_EQ(b.files[0], "b.png");
  EXPECT_EQ(b.boxes.at("b.png").size(), 2u);
  EXPECT_DOUBLE_EQ(b.boxes.at("b.png")[1].height, 8.0);
  EXPECT_TRUE(b.boxes.at("a.png").empty());
}

TEST(FingertipBoxes, ErrorsNameFileImageAndBox) {
  EXPECT_NE(boxesError("{").find("boxes.json: not valid JSON"), std::string::npos);
  EXPECT_NE(boxesError("[1]").find("top level"), std::string::npos);
  const std::string m = boxesError(R"({"x.png": [[1, 2, 3, 4], [1, 2, 3]]})");
  EXPECT_NE(m.find("image 'x.png' box 1"), std::string::npos) << m;
  EXPECT_NE(boxesError(R"({"x.png": [[1, 2, -3, 4]]})").find("negative"), std::string::npos);
  EXPECT_NE(boxesError(R"({"x.png": [[1, "a", 3, 4]]})").find("numbers"), std::string::npos);
  EXPECT_NE(boxesError(R"({"x.png": 5})").find("image 'x.png'"), std::string::npos);
}

TEST(SubjectTable, ReadsSubjectAndHandSide) {
  const SubjectTable t = SubjectTable::fromCsv(
      "id,age,aspectOfHand,imageName\r\n0000007,20,dorsal left,Hand_1.png\r\n0000008,30,dorsal "
      "right,Hand_2.png\r\n",
      "HandInfo.csv");
  ASSERT_TRUE(t.find("Hand_1.png"));
  EXPECT_EQ(t.find("Hand_1.png")->subject_id, "0000007");
  EXPECT_EQ(*t.find("Hand_1.png")->hand, "left");
  EXPECT_EQ(*t.find("sub/Hand_2.png")->hand, "right");  // matched by file name
  EXPECT_FALSE(t.find("Hand_3.png"));
}

TEST(SubjectTable, ReadsWhatSpreadsheetProgramsWrite) {
  // A byte-order mark before the header, quoted fields with commas and doubled quotes.
  const SubjectTable t = SubjectTable::fromCsv(
      "\xEF\xBB\xBF\"id\",\"notes\",aspectOfHand,imageName\r\n"
      "\"0000007\",\"nail polish, \"\"red\"\"\",dorsal left,\"Hand 1.png\"\r\n",
      "HandInfo.csv");
  ASSERT_TRUE(t.find("Hand 1.png"));
  EXPECT_EQ(t.find("Hand 1.png")->subject_id, "0000007");
  EXPECT_EQ(*t.find("Hand 1.png")->hand, "left");
}

TEST(SubjectTable, MissingColumnsAndShortLinesAreErrors) {
  auto error = [](const std::string& text) -> std::string {
    try {
      SubjectTable::fromCsv(text, "HandInfo.csv");
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error("age,imageName\n1,a.png\n").find("HandInfo.csv: no column 'id'"),
            std::string::npos);
  EXPECT_NE(error("id,age\n1,2\n").find("no column 'imageName'"), std::string::npos);
  EXPECT_NE(error("id,age,imageName\n1,2\n").find("line 2"), std::string::npos);
  EXPECT_NE(error("").find("empty file"), std::string::npos);
}

class BackgroundChoiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    namespace fs = std::filesystem;
    fs::create_directories(tmp / "set" / "images");
    fs::create_directories(tmp / "set" / "backgrounds");
    fs::create_directories(tmp / "bgs");
    test::spit(tmp / "set" / "backgrounds" / "s1.png", "x");    // relative to the labels folder
    test::spit(tmp / "set" / "images" / "only_here.png", "x");  // relative to the images folder
    test::spit(tmp / "bgs" / "0007.png", "x");
    rules.labels_dir = tmp / "set";
    rules.images_dir = tmp / "set" / "images";
  }
  test::TempFolder tmp;
  BackgroundRules rules;
};

TEST_F(BackgroundChoiceTest, LabelFieldRelativeToLabelsThenImages) {
  BackgroundChoice c = chooseBackground(rules, std::string("backgrounds/s1.png"), std::nullopt);
  EXPECT_EQ(c.source, BackgroundChoice::Source::LabelField);
  EXPECT_TRUE(c.error.empty());
  EXPECT_EQ(c.path, tmp / "set" / "backgrounds" / "s1.png");
  // The synthetic generator's convention: relative to the images folder.
  c = chooseBackground(rules, std::string("../backgrounds/s1.png"), std::nullopt);
  EXPECT_TRUE(c.error.empty()) << c.error;
  EXPECT_EQ(c.path, (tmp / "set" / "backgrounds" / "s1.png").lexically_normal());
  c = chooseBackground(rules, std::string("only_here.png"), std::nullopt);
  EXPECT_EQ(c.path, tmp / "set" / "images" / "only_here.png");
  c = chooseBackground(rules, std::string("nowhere.png"), std::nullopt);
  EXPECT_NE(c.error.find("'nowhere.png' not found"), std::string::npos) << c.error;
  EXPECT_NE(c.error.find((tmp / "set" / "images" / "nowhere.png").string()), std::string::npos)
      << c.error;
}

TEST_F(BackgroundChoiceTest, GlobalSubjectAndEstimated) {
  rules.subject_dir = tmp / "bgs";
  BackgroundChoice c = chooseBackground(rules, std::nullopt, std::string("0007"));
  EXPECT_EQ(c.source, BackgroundChoice::Source::SubjectFolder);
  EXPECT_TRUE(c.error.empty());
  c = chooseBackground(rules, std::nullopt, std::string("0008"));
  EXPECT_NE(c.error.find("subject 0008"), std::string::npos);
  // The label's own field wins over the subject folder.
  c = chooseBackground(rules, std::string("backgrounds/s1.png"), std::string("0007"));
  EXPECT_EQ(c.source, BackgroundChoice::Source::LabelField);
  // A global frame wins over everything.
  rules.global = tmp / "bgs" / "0007.png";
  c = chooseBackground(rules, std::string("backgrounds/s1.png"), std::string("0008"));
  EXPECT_EQ(c.source, BackgroundChoice::Source::Global);
  EXPECT_TRUE(c.error.empty());
  rules.global.reset();
  rules.subject_dir.reset();
  c = chooseBackground(rules, std::nullopt, std::string("0007"));
  EXPECT_EQ(c.source, BackgroundChoice::Source::Estimated);
  EXPECT_TRUE(c.path.empty());
}

}  // namespace
}  // namespace fj::core
