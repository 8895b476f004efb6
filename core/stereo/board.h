// Calibration boards: the chessboard and the ChArUco board, their specification on the command line
// and their detection in one image.
//
// Board frame (mm): origin at the board's first inner corner, x along its rows of inner corners,
// y along its columns, z = x cross y; the corners lie at z = 0. Chessboard corners are ordered
// canonically (see detectBoard) so that the same physical corner has the same index in every
// image, whatever order OpenCV's detector returned them in.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fj::core {

enum class BoardType { Chessboard, Charuco };

struct BoardSpec {
  BoardType type = BoardType::Chessboard;
  // Chessboard: inner corners per row and column (9x6 for 10x7 squares). ChArUco: squares per
  // row and column (its inner corners are one fewer each way).
  cv::Size size{9, 6};
  double square_mm = 25.0;
  double marker_mm = 18.0;                 // ChArUco only: side of the ArUco markers
  std::string dictionary = "DICT_4X4_50";  // ChArUco only: OpenCV's predefined dictionary name

  // Parses "chessboard:9x6:25mm" (inner corners, square side) or
  // "charuco:10x7:25mm:18mm[:DICT_4X4_50]" (squares, square side, marker side, dictionary).
  // The unit suffix "mm" is optional. Throws Error(InvalidOptions, "board", why).
  static BoardSpec parse(const std::string& text);
  std::string toString() const;  // the form parse() reads

  // Throws Error(InvalidOptions, "board", why) for fewer than 2 inner corners per side (3 squares
  // for ChArUco), more than 100 per side, non-positive lengths, markers not smaller than squares,
  // unknown dictionaries or dictionaries with too few markers for the board.
  void check() const;

  cv::Size innerCorners() const;  // inner-corner grid (chessboard: size; ChArUco: size - 1)
  int cornerCount() const { return innerCorners().area(); }
  // Board-frame position (mm, z = 0) of inner corner `id` (row-major over innerCorners()).
  cv::Point3f cornerPosition(int id) const;
};

// True when this build can detect ChArUco boards (OpenCV's aruco module was found).
bool charucoSupported();

struct BoardDetection {
  bool found = false;
  // Why not found, as a code the UI translates: "board_not_found", "too_few_corners",
  // "charuco_unsupported". Empty when found.
  std::string failure;
  std::vector<cv::Point2f> image_points;   // image px, sub-pixel
  std::vector<int> ids;                    // corner ids (cornerPosition), same order
  std::vector<cv::Point3f> object_points;  // board mm of those ids
};

// Finds the board in an 8-bit grey or BGR image. Chessboard: OpenCV's classic detector with
// cornerSubPix (a few hundredths of a px on sharp images), falling back to the sector-based
// detector (findChessboardCornersSB) on images that pass cv::checkChessboard but defeat the
// classic one. The order is made canonical: rows run so that the
// board's x and y axes appear clockwise in the image (as seen from the printed side), and corner 0
// is the corner whose outer corner square is black (when the two candidates differ in colour,
// which they do when the numbers of squares per row and column differ in parity); otherwise the
// one nearer the image's top-left. ChArUco: detectMarkers + interpolateCornersCharuco; at least
// `min_charuco_corners` corners are required.
BoardDetection detectBoard(const cv::Mat& image, const BoardSpec& spec,
                           int min_charuco_corners = 6);

}  // namespace fj::core
