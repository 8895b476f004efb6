#include "synth/stereo.h"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#ifdef FJ_HAVE_ARUCO
#include <opencv2/aruco/charuco.hpp>
#endif

#include "test_util.h"

namespace fj::core {
namespace {

cv::Mat poseMatrix(const PinholeCamera& cam) {
  cv::Mat P(3, 4, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) P.at<double>(r, c) = cam.R(r, c);
    P.at<double>(r, 3) = cam.t(r);
  }
  return P;
}

// Triangulates image px seen by both cameras (distortion removed exactly), table mm.
Eigen::Vector3d triangulate(const StereoCalibration& cal, const Eigen::Vector2d& l,
                            const Eigen::Vector2d& r) {
  const Eigen::Vector2d nl = cal.left.pixelToNormalized(l), nr = cal.right.pixelToNormalized(r);
  cv::Mat X;
  cv::triangulatePoints(poseMatrix(cal.left), poseMatrix(cal.right),
                        cv::Mat(cv::Point2d(nl.x(), nl.y())), cv::Mat(cv::Point2d(nr.x(), nr.y())),
                        X);
  return Eigen::Vector3d(X.at<double>(0), X.at<double>(1), X.at<double>(2)) / X.at<double>(3);
}

SynthOptions stereoOptions(std::uint64_t seed, cv::Size size = {640, 480}) {
  SynthOptions o;
  o.seed = seed;
  o.image_size = size;
  return o;
}

TEST(StereoGenerator, DefaultRigLooksLikeABumblebee) {
  const StereoCalibration c = defaultStereoCalibration();
  EXPECT_NO_THROW(c.check("default"));
  EXPECT_NEAR(c.baselineMm(), 120.0, 1.0);
  EXPECT_NEAR(c.left.centre().z(), 600.0, 2.0);
  EXPECT_NEAR(c.right.centre().z(), 600.0, 2.0);
  // Converging: each optical axis leans towards the other camera.
  EXPECT_GT(c.left.R.row(2).x(), 0.02);
  EXPECT_LT(c.right.R.row(2).x(), -0.02);
}

TEST(StereoGenerator, TriangulatedTruthMatchesTheThreeDTruth) {
  const StereoGenerator gen(stereoOptions(3));
  const StereoCalibration& cal = gen.calibration();
  for (int i = 0; i < 3; ++i) {
    const StereoFrame f = gen.pair(i);
    EXPECT_TRUE(f.left_view.fully_inside);
    EXPECT_TRUE(f.right_view.fully_inside);
    for (int k = 0; k < kHandKeypointCount; ++k) {
      const SynthKeypoint& l = f.left_view.keypoints[k];
      const SynthKeypoint& r = f.right_view.keypoints[k];
      EXPECT_EQ(l.table_mm, r.table_mm);
      EXPECT_LT((*cal.left.project(l.table_mm) - l.px).norm(), 1e-9);
      EXPECT_LT((*cal.right.project(r.table_mm) - r.px).norm(), 1e-9);
      EXPECT_LT((triangulate(cal, l.px, r.px) - l.table_mm).norm(), 0.01) << "keypoint " << k;
    }
    // The cameras see the hand from different places.
    EXPECT_GT((f.left_view.keypoints[12].px - f.right_view.keypoints[12].px).norm(), 50.0);
    EXPECT_FALSE(test::identical(f.left, f.right));
  }
  EXPECT_FALSE(test::identical(gen.backgroundLeft(), gen.backgroundRight()));
  // One table for the whole run.
  EXPECT_EQ(gen.pair(0).truth.table, gen.pair(1).truth.table);
}

TEST(StereoGenerator, StillPairsOnlyTremble) {
  const StereoGenerator gen(stereoOptions(4));
  const StereoFrame a = gen.stillPair(0), b = gen.stillPair(5);
  for (int k = 0; k < kHandKeypointCount; ++k)
    EXPECT_LT((a.left_view.keypoints[k].table_mm - b.left_view.keypoints[k].table_mm).norm(), 1.0);
}

// Detected chessboard corners in the order of the truth (the detector may start at any corner).
double matchCorners(const std::vector<cv::Point2f>& found,
                    const std::vector<Eigen::Vector2d>& truth, std::vector<cv::Point2f>& ordered) {
  double best = 1e18;
  for (int flip = 0; flip < 4; ++flip) {
    std::vector<cv::Point2f> o(54);
    double worst = 0.0;
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 9; ++i) {
        const int fi = (flip & 1) ? 8 - i : i, fj = (flip & 2) ? 5 - j : j;
        o[j * 9 + i] = found[fj * 9 + fi];
        const Eigen::Vector2d& t = truth[j * 9 + i];
        worst = std::max(worst, std::hypot(o[j * 9 + i].x - t.x(), o[j * 9 + i].y - t.y()));
      }
    if (worst < best) {
      best = worst;
      ordered = o;
    }
  }
  return best;
}

TEST(StereoGenerator, ChessboardsCalibrateTheRig) {
  const StereoGenerator gen(stereoOptions(5));
  const StereoCalibration& truth = gen.calibration();
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> left_pts, right_pts;
  std::vector<cv::Point3f> grid;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 9; ++i) grid.emplace_back(25.0f * i, 25.0f * j, 0.0f);
  for (int b = 0; b < 10; ++b) {
    const BoardView v = gen.board(b);
    ASSERT_EQ(v.corners_table.size(), 54u);
    std::vector<cv::Point2f> pl, pr, ol, orr;
    for (const auto& [img, pts] : {std::pair{&v.left, &pl}, std::pair{&v.right, &pr}}) {
      ASSERT_TRUE(cv::findChessboardCorners(*img, {9, 6}, *pts)) << "board " << b;
      cv::Mat grey;
      cv::cvtColor(*img, grey, cv::COLOR_BGR2GRAY);
      cv::cornerSubPix(grey, *pts, {5, 5}, {-1, -1},
                       {cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 60, 1e-4});
    }
    EXPECT_LT(matchCorners(pl, v.corners_left, ol), 0.3) << "board " << b;
    EXPECT_LT(matchCorners(pr, v.corners_right, orr), 0.3) << "board " << b;
    object.push_back(grid);
    left_pts.push_back(ol);
    right_pts.push_back(orr);
  }
  cv::Mat K1, D1, K2, D2, R, T, E, F;
  std::vector<cv::Mat> rv, tv;
  const double rms1 = cv::calibrateCamera(object, left_pts, {640, 480}, K1, D1, rv, tv);
  const double rms2 = cv::calibrateCamera(object, right_pts, {640, 480}, K2, D2, rv, tv);
  EXPECT_LT(rms1, 0.3);
  EXPECT_LT(rms2, 0.3);
  EXPECT_NEAR(K1.at<double>(0, 0), truth.left.fx, 0.01 * truth.left.fx);
  EXPECT_NEAR(K2.at<double>(1, 1), truth.right.fy, 0.01 * truth.right.fy);
  const double rms = cv::stereoCalibrate(object, left_pts, right_pts, K1, D1, K2, D2, {640, 480}, R,
                                         T, E, F, cv::CALIB_FIX_INTRINSIC);
  EXPECT_LT(rms, 0.3);
  EXPECT_NEAR(cv::norm(T), truth.baselineMm(), 1.0);
  Eigen::Matrix3d Re;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Re(r, c) = R.at<double>(r, c);
  const double angle = Eigen::AngleAxisd(Re.transpose() * truth.R).angle();
  EXPECT_LT(angle * 180.0 / 3.14159265358979, 0.2);
}

#ifdef FJ_HAVE_ARUCO
TEST(StereoGenerator, CharucoBoardIsDetected) {
  ASSERT_TRUE(charucoAvailable());
  const StereoGenerator gen(stereoOptions(6, {1024, 768}));
  const BoardView v = gen.board(0, BoardKind::Charuco);
  auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  auto board = cv::aruco::CharucoBoard::create(10, 7, 25.0f, 18.0f, dict);
  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> markers;
  cv::aruco::detectMarkers(v.left, dict, markers, ids);
  EXPECT_GE(ids.size(), 30u);
  cv::Mat corners, corner_ids;
  cv::aruco::interpolateCornersCharuco(markers, ids, v.left, board, corners, corner_ids);
  ASSERT_GE(corners.rows, 40);
  // OpenCV 4.6's ChArUco refinement reports corners +0.5 px off in x and y (its sub-pixel step
  // mixes pixel-corner and pixel-centre conventions: opencv/opencv#25539, fixed upstream by
  // opencv/opencv#28380); the truth uses pixel centres, as findChessboardCorners does.
  for (int i = 0; i < corners.rows; ++i) {
    const int id = corner_ids.at<int>(i);
    const cv::Point2f p = corners.at<cv::Point2f>(i) - cv::Point2f(0.5f, 0.5f);
    EXPECT_LT(std::hypot(p.x - v.corners_left[id].x(), p.y - v.corners_left[id].y()), 0.3) << id;
  }
}
#endif

}  // namespace
}  // namespace fj::core
