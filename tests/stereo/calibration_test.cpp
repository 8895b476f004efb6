#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "detector/errors.h"
#include "detector/image_io.h"
#include "stereo/stereo_calibrator.h"
#include "synth/stereo.h"
#include "test_scenes.h"

namespace fj::core {
namespace {

// Board pairs rendered through the test rig, and one board lying flat on the table ("table").
struct RenderedSet {
  StereoCalibration rig;
  std::vector<CalibrationImages> pairs;
  Eigen::Matrix4d table_board;
};

const RenderedSet& renderedSet(BoardType type) {
  static std::map<BoardType, RenderedSet> cache;
  auto it = cache.find(type);
  if (it != cache.end()) return it->second;
  RenderedSet set;
  set.rig = test::testRig();
  const BoardSpec spec = BoardSpec::parse(type == BoardType::Chessboard ? "chessboard:9x6:25mm"
                                                                        : "charuco:10x7:25mm:18mm");
  const test::BoardRenderer left(set.rig.left), right(set.rig.right);
  // ChArUco views lose their outermost corners (and the odd misplaced one is dropped), so the
  // principal point, and with it the table frame's origin, needs more views than the chessboard
  // for the same precision (9 views leave cx 3 px off).
  const std::vector<Eigen::Matrix4d> poses =
      test::boardPoses(set.rig, spec, type == BoardType::Chessboard ? 9 : 20, 11);
  unsigned seed = 1;
  for (std::size_t i = 0; i < poses.size(); ++i)
    set.pairs.push_back({"view" + std::to_string(i + 1), left.render(poses[i], spec, 1.0, seed++),
                         right.render(poses[i], spec, 1.0, seed++)});
  set.table_board = test::flatBoardPose(-105.0, 70.0, 0.08);
  set.pairs.push_back({"table", left.render(set.table_board, spec, 1.0, seed++),
                       right.render(set.table_board, spec, 1.0, seed++)});
  return cache.emplace(type, std::move(set)).first->second;
}

void expectRecovered(const CalibrationReport& report, const RenderedSet& set) {
  const StereoCalibration& c = report.calibration;
  EXPECT_EQ(report.used_pairs, static_cast<int>(set.pairs.size()));
  EXPECT_NEAR(c.baselineMm() / set.rig.baselineMm(), 1.0, 0.005);  // the 0.5 %
  EXPECT_LT(report.rms_stereo_px, 0.3);
  EXPECT_LT(report.rms_left_px, 0.3);
  EXPECT_NEAR(c.left.fx, set.rig.left.fx, 0.01 * set.rig.left.fx);
  EXPECT_NEAR(c.right.fy, set.rig.right.fy, 0.01 * set.rig.right.fy);
  EXPECT_NEAR(c.left.cx, set.rig.left.cx, 5.0);
  EXPECT_LT((c.R - set.rig.R).cwiseAbs().maxCoeff(), 5e-3);  // 0.3 degrees
  // The table frame: origin at the flat board's first inner corner, x along its rows, z up.
  EXPECT_EQ(report.table_pair, "table");
  EXPECT_TRUE(report.table_from_flat_board);
  EXPECT_TRUE(report.warnings.empty());
  const Eigen::Matrix4d& B = set.table_board;
  Eigen::Matrix4d expected_frame = Eigen::Matrix4d::Identity();  // calibrated table -> true table
  expected_frame.block<3, 1>(0, 0) = B.block<3, 1>(0, 0);
  expected_frame.block<3, 1>(0, 2) = Eigen::Vector3d::UnitZ();
  expected_frame.block<3, 1>(0, 1) = Eigen::Vector3d::UnitZ().cross(B.block<3, 1>(0, 0));
  expected_frame.block<3, 1>(0, 3) = B.block<3, 1>(0, 3);
  const Eigen::Matrix4d expected = set.rig.table_to_left * expected_frame;
  EXPECT_LT((c.table_to_left.topLeftCorner<3, 3>() - expected.topLeftCorner<3, 3>())
                .cwiseAbs()
                .maxCoeff(),
            3e-3);
  EXPECT_LT((c.table_to_left.topRightCorner<3, 1>() - expected.topRightCorner<3, 1>()).norm(), 1.5);
  c.check("calibration");
}

TEST(StereoCalibration, RecoversARenderedChessboardRig) {
  const RenderedSet& set = renderedSet(BoardType::Chessboard);
  CalibrationOptions o;
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  o.table_to_robot = set.rig.table_to_robot;
  int calls = 0;
  const CalibrationReport report = calibrateStereoImages(set.pairs, o, [&](int d, int t, auto&) {
    EXPECT_LE(d, t);
    ++calls;
    return true;
  });
  EXPECT_GT(calls, static_cast<int>(set.pairs.size()));
  expectRecovered(report, set);
  EXPECT_EQ(report.calibration.table_to_robot, set.rig.table_to_robot);
  for (const PairReport& p : report.pairs) {
    EXPECT_TRUE(p.used_stereo) << p.name << ": " << p.failure << " " << p.detail;
    EXPECT_EQ(p.common_corners, 54);
    EXPECT_EQ(p.defines_table, p.name == "table");
  }
}

TEST(StereoCalibration, RecoversARenderedCharucoRig) {
  if (!charucoSupported()) GTEST_SKIP() << "this build has no OpenCV aruco module";
  const RenderedSet& set = renderedSet(BoardType::Charuco);
  CalibrationOptions o;
  o.board = BoardSpec::parse("charuco:10x7:25mm:18mm");
  expectRecovered(calibrateStereoImages(set.pairs, o), set);
}

TEST(StereoCalibration, RecoversTheBaselineFromGeneratedBoardImages) {
  // The synthetic generator's own board renders (core/synth) of its default Bumblebee-like rig.
  SynthOptions options;
  options.seed = 21;
  const StereoGenerator gen(options);
  std::vector<CalibrationImages> pairs;
  for (int i = 0; i < 8; ++i) {
    BoardView v = gen.board(i);
    pairs.push_back({"board" + std::to_string(i), v.left, v.right});
  }
  CalibrationOptions o;
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  const CalibrationReport r = calibrateStereoImages(pairs, o);
  EXPECT_EQ(r.used_pairs, 8);
  EXPECT_NEAR(r.calibration.baselineMm() / gen.calibration().baselineMm(), 1.0, 0.005);
  EXPECT_LT(r.rms_stereo_px, 0.3);
  // No board lay on the table: the first pair stands in, with a warning.
  EXPECT_FALSE(r.table_from_flat_board);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("table"), std::string::npos);

  if (charucoAvailable() && charucoSupported()) {
    std::vector<CalibrationImages> charuco;
    for (int i = 0; i < 6; ++i) {
      BoardView v = gen.board(100 + i, BoardKind::Charuco);
      charuco.push_back({"charuco" + std::to_string(i), v.left, v.right});
    }
    o.board = BoardSpec::parse("charuco:10x7:25mm:18mm");
    const CalibrationReport rc = calibrateStereoImages(charuco, o);
    EXPECT_NEAR(rc.calibration.baselineMm() / gen.calibration().baselineMm(), 1.0, 0.005);
  }
}

TEST(StereoCalibration, ReportsRejectedPairsAndWhy) {
  const RenderedSet& set = renderedSet(BoardType::Chessboard);
  std::vector<CalibrationImages> pairs(set.pairs.begin(), set.pairs.begin() + 6);
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  pairs.push_back({"no_board_right", set.pairs[6].left, blank});
  pairs.push_back({"no_board_left", blank, set.pairs[7].right});
  pairs.push_back({"nothing", blank, blank});
  pairs.push_back({"small", cv::Mat(240, 320, CV_8UC3, cv::Scalar(0)), blank});
  pairs.push_back({"float", cv::Mat(480, 640, CV_32FC2, cv::Scalar(0)), blank});
  CalibrationOptions o;
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  const CalibrationReport r = calibrateStereoImages(pairs, o);
  EXPECT_EQ(r.used_pairs, 6);
  std::map<std::string, std::string> failure;
  for (const PairReport& p : r.pairs) failure[p.name] = p.failure;
  EXPECT_EQ(failure["no_board_right"], "board_not_found_right");
  EXPECT_EQ(failure["no_board_left"], "board_not_found_left");
  EXPECT_EQ(failure["nothing"], "board_not_found_both");
  EXPECT_EQ(failure["small"], "size_mismatch");
  EXPECT_EQ(failure["float"], "left_unreadable");
  // A pair with the board in one image still serves that camera's intrinsics.
  for (const PairReport& p : r.pairs)
    if (p.name == "no_board_right") {
      EXPECT_TRUE(p.used_left);
      EXPECT_FALSE(p.used_right);
      EXPECT_FALSE(p.used_stereo);
    }
  const std::string json = calibrationReportJson(r);
  EXPECT_NE(json.find("\"board_not_found_right\""), std::string::npos);
  EXPECT_NE(json.find("\"rms_px\""), std::string::npos);
}

TEST(StereoCalibration, FailsClearlyWithTooFewPairs) {
  const RenderedSet& set = renderedSet(BoardType::Chessboard);
  std::vector<CalibrationImages> pairs(set.pairs.begin(), set.pairs.begin() + 2);
  const cv::Mat blank(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
  pairs.push_back({"blank", blank, blank});
  CalibrationOptions o;
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  try {
    calibrateStereoImages(pairs, o);
    FAIL() << "calibrated from two pairs";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidCalibration);
    const std::string m = e.what();
    EXPECT_NE(m.find("only 2 of 3 pairs"), std::string::npos) << m;
    EXPECT_NE(m.find("board_not_found_both"), std::string::npos) << m;
  }
  // A named table pair that does not exist.
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  o.table_pair = "floor";
  EXPECT_THROW(calibrateStereoImages(set.pairs, o), Error);
}

TEST(StereoCalibration, CanBeCancelled) {
  const RenderedSet& set = renderedSet(BoardType::Chessboard);
  CalibrationOptions o;
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  EXPECT_THROW(calibrateStereoImages(set.pairs, o, [](int done, int, auto&) { return done < 2; }),
               CalibrationCancelled);
}

TEST(StereoCalibration, FindsPairsInBothFolderLayouts) {
  const RenderedSet& set = renderedSet(BoardType::Chessboard);
  test::TempDir dir;
  std::filesystem::create_directories(dir / "a" / "left");
  std::filesystem::create_directories(dir / "a" / "right");
  std::filesystem::create_directories(dir / "b");
  for (int i = 0; i < 5; ++i) {
    const std::string n = "0" + std::to_string(i + 1) + ".png";
    cv::imwrite((dir / "a" / "left" / n).string(), set.pairs[static_cast<std::size_t>(i)].left);
    cv::imwrite((dir / "a" / "right" / n).string(), set.pairs[static_cast<std::size_t>(i)].right);
    cv::imwrite((dir / "b" / ("left_" + n)).string(), set.pairs[static_cast<std::size_t>(i)].left);
    cv::imwrite((dir / "b" / ("right_" + n)).string(),
                set.pairs[static_cast<std::size_t>(i)].right);
  }
  cv::imwrite((dir / "b" / "Table-Left.png").string(), set.pairs.back().left);
  cv::imwrite((dir / "b" / "Table-Right.png").string(), set.pairs.back().right);
  cv::imwrite((dir / "b" / "left_orphan.png").string(), set.pairs.back().left);
  const auto a = findCalibrationPairs(dir / "a");
  ASSERT_EQ(a.size(), 5u);
  EXPECT_EQ(a[0].name, "01");
  EXPECT_EQ(a[0].right, dir / "a" / "right" / "01.png");
  const auto b = findCalibrationPairs(dir / "b");
  ASSERT_EQ(b.size(), 7u);
  std::map<std::string, CalibrationPair> by;
  for (const auto& p : b) by[p.name] = p;
  EXPECT_EQ(by["Table"].right, dir / "b" / "Table-Right.png");
  EXPECT_TRUE(by["orphan"].right.empty());
  EXPECT_EQ(by["01"].right, dir / "b" / "right_01.png");
  // The files calibrate too: the orphan is reported, "Table" defines the table frame.
  CalibrationOptions o;
  o.board = BoardSpec::parse("chessboard:9x6:25mm");
  const CalibrationReport r = calibrateStereo(b, o);
  EXPECT_EQ(r.table_pair, "Table");
  for (const PairReport& p : r.pairs)
    if (p.name == "orphan") {
      EXPECT_EQ(p.failure, "right_missing");
    }
  EXPECT_THROW(findCalibrationPairs(dir / "missing"), Error);
  std::filesystem::create_directories(dir / "empty");
  EXPECT_THROW(findCalibrationPairs(dir / "empty"), Error);
}

}  // namespace
}  // namespace fj::core
