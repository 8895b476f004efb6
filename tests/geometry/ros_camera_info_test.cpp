#include "geometry/ros_camera_info.h"

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <regex>

#include "detector/errors.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

// As camera_calibration_parsers writes it (ROS 1 / ROS 2), with a comment and a data sequence that
// runs over two lines, as some tools write them.
const char* kRosFile = R"(# written by a camera calibration tool
image_width: 1024
image_height: 768
camera_name: narrow_stereo/left
camera_matrix:
  rows: 3
  cols: 3
  data: [1536.123, 0, 514.5, 0, 1537.25, 381.75,
         0, 0, 1]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [-0.082, 0.061, 0.00045, -0.00031, -0.012]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]
projection_matrix:
  rows: 3
  cols: 4
  data: [1536.123, 0, 514.5, 0, 0, 1537.25, 381.75, 0, 0, 0, 1, 0]
)";

void expectInvalid(const std::string& text, const std::string& key) {
  try {
    parseRosCameraInfo(text, "left.yaml");
    ADD_FAILURE() << "accepted text for " << key;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration);
    EXPECT_EQ(e.subject(), "left.yaml");
    if (!key.empty()) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

TEST(RosCameraInfo, ReadsTheRosLayout) {
  const RosCameraInfo info = parseRosCameraInfo(kRosFile, "left.yaml");
  EXPECT_EQ(info.image_width, 1024);
  EXPECT_EQ(info.image_height, 768);
  EXPECT_EQ(info.camera_name, "narrow_stereo/left");
  EXPECT_DOUBLE_EQ(info.camera_matrix[0], 1536.123);
  EXPECT_DOUBLE_EQ(info.camera_matrix[5], 381.75);
  EXPECT_DOUBLE_EQ(info.camera_matrix[8], 1.0);
  ASSERT_EQ(info.distortion_coefficients.size(), 5u);
  EXPECT_DOUBLE_EQ(info.distortion_coefficients[2], 0.00045);
  EXPECT_DOUBLE_EQ(info.projection_matrix[10], 1.0);
  const PinholeCamera cam = cameraFromRosCameraInfo(info, "left.yaml");
  EXPECT_DOUBLE_EQ(cam.fy, 1537.25);
  EXPECT_DOUBLE_EQ(cam.distortion.k3, -0.012);
}

TEST(RosCameraInfo, AcceptsHeadersBlockSequencesAndQuotes) {
  std::string text = std::string("%YAML 1.2\n---\n") + kRosFile;
  text = std::regex_replace(text, std::regex("camera_name: narrow_stereo/left"),
                            "camera_name: \"left camera #1\"  # quoted, with a hash");
  text =
      std::regex_replace(text, std::regex(R"(data: \[-0.082, 0.061, 0.00045, -0.00031, -0.012\])"),
                         "data:\n  - -0.082\n  - 0.061\n  - 0.00045\n  - -0.00031\n  - -0.012");
  const RosCameraInfo info = parseRosCameraInfo(text, "left.yaml");
  EXPECT_EQ(info.camera_name, "left camera #1");
  EXPECT_DOUBLE_EQ(info.distortion_coefficients[4], -0.012);
}

TEST(RosCameraInfo, WriteReadRoundTripIsExact) {
  PlumbBob d{-0.0812345678901234, 0.0612, 0.000451, -0.000312, -0.0123};
  const PinholeCamera cam =
      PinholeCamera::lookAt({1024, 768}, 1536.123456789, 1537.987654321, 514.51, 381.77, d,
                            {0, 0, 600}, {0, 0, 0}, {1, 0, 0});
  const RosCameraInfo info = toRosCameraInfo(cam, "left");
  const RosCameraInfo back = parseRosCameraInfo(toRosYaml(info), "memory");
  EXPECT_EQ(back.image_width, info.image_width);
  EXPECT_EQ(back.camera_name, "left");
  EXPECT_EQ(back.camera_matrix, info.camera_matrix);
  EXPECT_EQ(back.distortion_coefficients, info.distortion_coefficients);
  EXPECT_EQ(back.rectification_matrix, info.rectification_matrix);
  EXPECT_EQ(back.projection_matrix, info.projection_matrix);
  // Names that need quotes survive too.
  RosCameraInfo odd = info;
  odd.camera_name = "cam: \"left\" #2";
  EXPECT_EQ(parseRosCameraInfo(toRosYaml(odd), "memory").camera_name, odd.camera_name);
  // Through a file.
  const fs::path path =
      fs::temp_directory_path() / ("fj_ros_" + std::to_string(::getpid()) + ".yaml");
  saveRosCameraInfo(path, info);
  EXPECT_EQ(loadRosCameraInfo(path).camera_matrix, info.camera_matrix);
  fs::remove(path);
}

TEST(RosCameraInfo, RefusesEverythingElseNamingFileAndKey) {
  const std::string good = kRosFile;
  auto drop = [&](const std::string& line) {
    std::string t = good;
    t.erase(t.find(line), line.size());
    return t;
  };
  expectInvalid(drop("image_width: 1024\n"), "'image_width'");
  expectInvalid(drop("camera_name: narrow_stereo/left\n"), "'camera_name'");
  expectInvalid(good + "binning_x: 1\n", "'binning_x'");        // unknown key
  expectInvalid(good + "image_width: 640\n", "'image_width'");  // duplicate
  expectInvalid(std::regex_replace(good, std::regex("cols: 5"), "cols: 4"),
                "'distortion_coefficients.data'");  // rows*cols mismatch
  expectInvalid(std::regex_replace(good, std::regex("plumb_bob"), "rational_polynomial"),
                "'distortion_model'");
  expectInvalid(std::regex_replace(good, std::regex("1537.25, 381.75,"), "1537.25, abc,"),
                "'camera_matrix.data'");
  expectInvalid(std::regex_replace(good, std::regex("-0.082"), ".nan"),
                "'distortion_coefficients.data'");
  expectInvalid(std::regex_replace(good, std::regex("1536.123, 0, 514.5, 0, 1537.25"),
                                   "-1536.123, 0, 514.5, 0, 1537.25"),
                "'camera_matrix'");
  expectInvalid(
      std::regex_replace(good, std::regex("  rows: 3\n  cols: 4"), "  rows: 4\n  cols: 3"),
      "'projection_matrix'");
  expectInvalid(std::regex_replace(good, std::regex("image_height: 768"), "image_height: -768"),
                "'image_height'");
  expectInvalid(std::regex_replace(good, std::regex("image_height: 768"), "image_height: 7.5"),
                "'image_height'");
  expectInvalid(std::regex_replace(good, std::regex("  rows: 1\n"), "\trows: 1\n"), "tabs");
  expectInvalid(
      std::regex_replace(
          good,
          std::regex(
              R"(rectification_matrix:\n  rows: 3\n  cols: 3\n  data: \[1, 0, 0, 0, 1, 0, 0, 0, 1\])"),
          "rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}"),
      "'rectification_matrix'");
  expectInvalid(std::regex_replace(good, std::regex(R"(0, 0, 1\]\n)"), "0, 0, 1\n"), "']'");
  expectInvalid("", "'image_width'");
  expectInvalid("- 1\n- 2\n", "");
  // The line number is given.
  try {
    parseRosCameraInfo(std::regex_replace(good, std::regex("1537.25, 381.75,"), "1537.25, abc,"),
                       "f");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("line 8"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadRosCameraInfo("/nonexistent/left.yaml"), Error);
}

}  // namespace
}  // namespace fj::core
