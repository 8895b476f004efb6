#include "stereo/board.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "detector/errors.h"
#include "test_scenes.h"

namespace fj::core {
namespace {

TEST(BoardSpec, ParsesChessboardAndCharuco) {
  const BoardSpec c = BoardSpec::parse("chessboard:9x6:25mm");
  EXPECT_EQ(c.type, BoardType::Chessboard);
  EXPECT_EQ(c.size, cv::Size(9, 6));
  EXPECT_DOUBLE_EQ(c.square_mm, 25.0);
  EXPECT_EQ(c.cornerCount(), 54);
  EXPECT_EQ(c.toString(), "chessboard:9x6:25mm");
  EXPECT_EQ(BoardSpec::parse("chessboard:7x5:30.5").square_mm, 30.5);

  const BoardSpec a = BoardSpec::parse("charuco:10x7:25mm:18mm");
  EXPECT_EQ(a.type, BoardType::Charuco);
  EXPECT_EQ(a.innerCorners(), cv::Size(9, 6));
  EXPECT_EQ(a.dictionary, "DICT_4X4_50");
  EXPECT_EQ(BoardSpec::parse(a.toString()).toString(), a.toString());
  EXPECT_EQ(BoardSpec::parse("charuco:5x5:40mm:30mm:DICT_5X5_100").dictionary, "DICT_5X5_100");
  const cv::Point3f p = c.cornerPosition(10);
  EXPECT_FLOAT_EQ(p.x, 25.f);
  EXPECT_FLOAT_EQ(p.y, 25.f);
}

TEST(BoardSpec, RejectsMalformedSpecsNamingTheProblem) {
  auto message = [](const std::string& text) -> std::string {
    try {
      BoardSpec::parse(text);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::InvalidOptions);
      EXPECT_EQ(e.subject(), "board");
      return e.what();
    }
    ADD_FAILURE() << "accepted " << text;
    return "";
  };
  EXPECT_NE(message("checkerboard:9x6:25mm").find("unknown board type"), std::string::npos);
  EXPECT_NE(message("chessboard:9by6:25mm").find("COLSxROWS"), std::string::npos);
  EXPECT_NE(message("chessboard:9x6:wide").find("length in mm"), std::string::npos);
  EXPECT_NE(message("chessboard:9x6").find("chessboard:COLSxROWS"), std::string::npos);
  EXPECT_NE(message("chessboard:1x6:25mm").find("at least 3"), std::string::npos);
  // OpenCV's detector refuses 2 inner corners along a side (it used to abort the calibration).
  EXPECT_NE(message("chessboard:2x6:25mm").find("at least 3"), std::string::npos);
  EXPECT_NE(message("chessboard:9x2:25mm").find("at least 3"), std::string::npos);
  EXPECT_NE(message("chessboard:9x6:0mm").find("square side"), std::string::npos);
  EXPECT_NE(message("chessboard:9x6:1e-300mm").find("square side"), std::string::npos);
  EXPECT_NE(message("charuco:9x6:25mm:1e-300mm").find("marker side"), std::string::npos);
  EXPECT_NE(message("charuco:10x7:25mm:30mm").find("smaller than the square"), std::string::npos);
  EXPECT_NE(message("charuco:10x7:25mm:18mm:DICT_9X9").find("unknown ArUco dictionary"),
            std::string::npos);
  EXPECT_NE(message("charuco:20x20:25mm:18mm:DICT_4X4_50").find("markers"), std::string::npos);
}

TEST(BoardDetection, FindsARenderedChessboardInCanonicalOrder) {
  const StereoCalibration rig = test::testRig();
  const BoardSpec spec = BoardSpec::parse("chessboard:9x6:25mm");
  const test::BoardRenderer renderer(rig.left);
  const Eigen::Matrix4d pose = test::flatBoardPose(-100.0, 55.0, 0.2);
  const cv::Mat image = renderer.render(pose, spec);
  const BoardDetection d = detectBoard(image, spec);
  ASSERT_TRUE(d.found) << d.failure;
  ASSERT_EQ(d.image_points.size(), 54u);
  // Every corner where the camera sees it, corner 0 at the board origin.
  double worst = 0.0;
  for (int i = 0; i < 54; ++i) {
    const cv::Point3f b = spec.cornerPosition(i);
    const Eigen::Vector3d t =
        pose.topLeftCorner<3, 3>() * Eigen::Vector3d(b.x, b.y, b.z) + pose.topRightCorner<3, 1>();
    const Eigen::Vector2d px = *rig.left.project(t);
    worst = std::max(worst, (px - Eigen::Vector2d(d.image_points[static_cast<std::size_t>(i)].x,
                                                  d.image_points[static_cast<std::size_t>(i)].y))
                                .norm());
  }
  EXPECT_LT(worst, 0.25);

  // The same board turned by 180 degrees in the image still numbers the same physical corners.
  cv::Mat turned;
  cv::rotate(image, turned, cv::ROTATE_180);
  const BoardDetection t = detectBoard(turned, spec);
  ASSERT_TRUE(t.found);
  const cv::Point2f c0(static_cast<float>(image.cols - 1) - t.image_points[0].x,
                       static_cast<float>(image.rows - 1) - t.image_points[0].y);
  EXPECT_LT(cv::norm(c0 - d.image_points[0]), 0.5);
}

TEST(BoardDetection, ReportsWhyNothingWasFound) {
  const BoardSpec spec = BoardSpec::parse("chessboard:9x6:25mm");
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(120, 120, 120));
  const BoardDetection d = detectBoard(blank, spec);
  EXPECT_FALSE(d.found);
  EXPECT_EQ(d.failure, "board_not_found");
  EXPECT_TRUE(d.image_points.empty());
}

TEST(BoardDetection, FindsARenderedCharucoBoard) {
  if (!charucoSupported()) GTEST_SKIP() << "this build has no OpenCV aruco module";
  const StereoCalibration rig = test::testRig();
  const BoardSpec spec = BoardSpec::parse("charuco:10x7:25mm:18mm");
  const test::BoardRenderer renderer(rig.left);
  const Eigen::Matrix4d pose = test::flatBoardPose(-110.0, 60.0, 0.1);
  const BoardDetection d = detectBoard(renderer.render(pose, spec), spec);
  ASSERT_TRUE(d.found) << d.failure;
  EXPECT_GE(d.ids.size(), 40u);
  double worst = 0.0;
  for (std::size_t i = 0; i < d.ids.size(); ++i) {
    const cv::Point3f b = spec.cornerPosition(d.ids[i]);
    const Eigen::Vector3d t =
        pose.topLeftCorner<3, 3>() * Eigen::Vector3d(b.x, b.y, b.z) + pose.topRightCorner<3, 1>();
    worst = std::max(
        worst,
        (*rig.left.project(t) - Eigen::Vector2d(d.image_points[i].x, d.image_points[i].y)).norm());
  }
  EXPECT_LT(worst, 0.5);
}

}  // namespace
}  // namespace fj::core
