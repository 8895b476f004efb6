#include "stereo/board.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <utility>

#include "detector/errors.h"
#include "detector/image_io.h"

#if defined(FJ_HAVE_ARUCO)
#include <opencv2/aruco/charuco.hpp>
#endif

namespace fj::core {
namespace {

// Drops corners that disagree with their grid neighbours: OpenCV's ChArUco interpolation puts the
// odd corner several px off on tilted boards (measured on rendered boards). Each corner is
// predicted from the corners around it (up to two squares away) through a homography fitted with
// least median of squares, which ignores a misplaced neighbour; over so small a part of the image
// lens distortion moves the corners by a few tenths of a px from any homography. A corner further
// than max(1 px, 4 % of the local spacing) from its prediction is dropped; corners with fewer than
// five neighbours are kept as they are.
void dropGridOutliers(std::vector<cv::Point2f>& corners, std::vector<int>& ids, cv::Size grid) {
  std::map<int, std::size_t> at;
  for (std::size_t i = 0; i < ids.size(); ++i) at[ids[i]] = i;
  std::vector<bool> drop(corners.size(), false);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const int r = ids[i] / grid.width, c = ids[i] % grid.width;
    std::vector<cv::Point2f> board, image;
    for (int dr = -2; dr <= 2; ++dr)
      for (int dc = -2; dc <= 2; ++dc) {
        if ((dr == 0 && dc == 0) || r + dr < 0 || c + dc < 0 || r + dr >= grid.height ||
            c + dc >= grid.width)
          continue;
        const auto it = at.find((r + dr) * grid.width + (c + dc));
        if (it == at.end()) continue;
        board.emplace_back(static_cast<float>(dc), static_cast<float>(dr));
        image.push_back(corners[it->second]);
      }
    if (board.size() < 5) continue;
    const cv::Mat H = cv::findHomography(board, image, cv::LMEDS);
    if (H.empty()) continue;
    std::vector<cv::Point2f> predicted;
    cv::perspectiveTransform(std::vector<cv::Point2f>{{0.f, 0.f}, {1.f, 0.f}, {0.f, 1.f}},
                             predicted, H);
    const double spacing =
        0.5 * (cv::norm(predicted[1] - predicted[0]) + cv::norm(predicted[2] - predicted[0]));
    drop[i] = cv::norm(corners[i] - predicted[0]) > std::max(1.0, 0.04 * spacing);
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (drop[i]) continue;
    corners[kept] = corners[i];
    ids[kept] = ids[i];
    ++kept;
  }
  corners.resize(kept);
  ids.resize(kept);
}

[[noreturn]] void bad(const std::string& why) {
  throw Error(ErrorCode::InvalidOptions, "board", why);
}

std::string shortNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct DictionaryInfo {
  const char* name;
  int id;  // cv::aruco::PREDEFINED_DICTIONARY_NAME
  int markers;
};
// The values of cv::aruco::PREDEFINED_DICTIONARY_NAME (stable since OpenCV 3.x).
constexpr std::array<DictionaryInfo, 17> kDictionaries = {{{"DICT_4X4_50", 0, 50},
                                                           {"DICT_4X4_100", 1, 100},
                                                           {"DICT_4X4_250", 2, 250},
                                                           {"DICT_4X4_1000", 3, 1000},
                                                           {"DICT_5X5_50", 4, 50},
                                                           {"DICT_5X5_100", 5, 100},
                                                           {"DICT_5X5_250", 6, 250},
                                                           {"DICT_5X5_1000", 7, 1000},
                                                           {"DICT_6X6_50", 8, 50},
                                                           {"DICT_6X6_100", 9, 100},
                                                           {"DICT_6X6_250", 10, 250},
                                                           {"DICT_6X6_1000", 11, 1000},
                                                           {"DICT_7X7_50", 12, 50},
                                                           {"DICT_7X7_100", 13, 100},
                                                           {"DICT_7X7_250", 14, 250},
                                                           {"DICT_7X7_1000", 15, 1000},
                                                           {"DICT_ARUCO_ORIGINAL", 16, 1024}}};

const DictionaryInfo* findDictionary(const std::string& name) {
  for (const DictionaryInfo& d : kDictionaries)
    if (name == d.name) return &d;
  return nullptr;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t p = 0;
  while (true) {
    const std::size_t q = s.find(sep, p);
    out.push_back(s.substr(p, q == std::string::npos ? std::string::npos : q - p));
    if (q == std::string::npos) break;
    p = q + 1;
  }
  return out;
}

cv::Size parseGrid(const std::string& text, const std::string& what) {
  const std::size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  if (x != std::string::npos) {
    const auto a = std::from_chars(text.data(), text.data() + x, w);
    const auto b = std::from_chars(text.data() + x + 1, text.data() + text.size(), h);
    if (a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() &&
        b.ptr == text.data() + text.size())
      return {w, h};
  }
  bad(what + " must look like COLSxROWS (e.g. 9x6), got '" + text + "'");
}

double parseLength(const std::string& text, const std::string& what) {
  std::string t = text;
  if (t.size() > 2 && t.compare(t.size() - 2, 2, "mm") == 0) t.resize(t.size() - 2);
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    bad(what + " must be a length in mm (e.g. 25mm), got '" + text + "'");
  return v;
}

// Mean grey level in a disc, or -1 when the disc leaves the image.
double meanGrey(const cv::Mat& grey, cv::Point2f c, float radius) {
  const int r = std::max(1, static_cast<int>(std::lround(radius)));
  const cv::Rect box(static_cast<int>(std::lround(c.x)) - r, static_cast<int>(std::lround(c.y)) - r,
                     2 * r + 1, 2 * r + 1);
  if ((box & cv::Rect(0, 0, grey.cols, grey.rows)) != box) return -1.0;
  cv::Mat mask = cv::Mat::zeros(box.size(), CV_8U);
  cv::circle(mask, {r, r}, r, cv::Scalar(255), cv::FILLED);
  return cv::mean(grey(box), mask)[0];
}

// Reorders the W x H corner grid of findChessboardCorners into the canonical order (see header).
void canonicalOrder(std::vector<cv::Point2f>& c, cv::Size grid, const cv::Mat& grey) {
  const int W = grid.width, H = grid.height;
  auto at = [&](int col, int row) -> cv::Point2f& {
    return c[static_cast<std::size_t>(row * W + col)];
  };
  // 1. Handedness: x (along a row) and y (down the columns) clockwise in the image.
  const cv::Point2f vx = at(1, 0) - at(0, 0), vy = at(0, 1) - at(0, 0);
  if (vx.x * vy.y - vx.y * vy.x < 0.f) {
    for (int row = 0; row < H; ++row) std::reverse(c.begin() + row * W, c.begin() + (row + 1) * W);
  }
  // 2. The 180 degree ambiguity: the colour of the corner squares outside corners 0 and N-1.
  bool reverse = false;
  bool decided = false;
  if ((W + H) % 2 == 1) {  // (W+1) x (H+1) squares: the two corner squares differ in colour
    const cv::Point2f first =
        at(0, 0) - 0.5f * (at(1, 0) - at(0, 0)) - 0.5f * (at(0, 1) - at(0, 0));
    const cv::Point2f last = at(W - 1, H - 1) + 0.5f * (at(W - 1, H - 1) - at(W - 2, H - 1)) +
                             0.5f * (at(W - 1, H - 1) - at(W - 1, H - 2));
    const float radius = 0.2f * static_cast<float>(cv::norm(at(1, 0) - at(0, 0)));
    const double g0 = meanGrey(grey, first, radius), g1 = meanGrey(grey, last, radius);
    if (g0 >= 0.0 && g1 >= 0.0 && std::abs(g0 - g1) > 20.0) {
      reverse = g1 < g0;  // corner 0 must touch the black corner square
      decided = true;
    }
  }
  if (!decided) {
    const cv::Point2f a = at(0, 0), b = at(W - 1, H - 1);
    reverse = b.x + b.y < a.x + a.y;
  }
  if (reverse) std::reverse(c.begin(), c.end());
}

}  // namespace

BoardSpec BoardSpec::parse(const std::string& text) {
  const std::vector<std::string> parts = split(text, ':');
  BoardSpec spec;
  if (parts[0] == "chessboard") {
    if (parts.size() != 3)
      bad("a chessboard is given as chessboard:COLSxROWS:SQUAREmm (inner corners, e.g. "
          "chessboard:9x6:25mm), got '" +
          text + "'");
    spec.type = BoardType::Chessboard;
    spec.size = parseGrid(parts[1], "the chessboard's inner corners");
    spec.square_mm = parseLength(parts[2], "the square side");
  } else if (parts[0] == "charuco") {
    if (parts.size() != 4 && parts.size() != 5)
      bad("a ChArUco board is given as charuco:COLSxROWS:SQUAREmm:MARKERmm[:DICTIONARY] (squares, "
          "e.g. charuco:10x7:25mm:18mm:DICT_4X4_50), got '" +
          text + "'");
    spec.type = BoardType::Charuco;
    spec.size = parseGrid(parts[1], "the ChArUco board's squares");
    spec.square_mm = parseLength(parts[2], "the square side");
    spec.marker_mm = parseLength(parts[3], "the marker side");
    if (parts.size() == 5) spec.dictionary = parts[4];
  } else {
    bad("unknown board type '" + parts[0] + "' (expected chessboard or charuco) in '" + text + "'");
  }
  spec.check();
  return spec;
}

std::string BoardSpec::toString() const {
  std::string s = type == BoardType::Chessboard ? "chessboard:" : "charuco:";
  s += std::to_string(size.width) + "x" + std::to_string(size.height) + ":" +
       shortNumber(square_mm) + "mm";
  if (type == BoardType::Charuco) s += ":" + shortNumber(marker_mm) + "mm:" + dictionary;
  return s;
}

void BoardSpec::check() const {
  // OpenCV's chessboard detector needs more than 2 inner corners along each side; a ChArUco board
  // of 3 x 3 squares has 2 x 2 inner corners.
  const int min_side = 3;
  const char* unit = type == BoardType::Chessboard ? "inner corners" : "squares";
  if (size.width < min_side || size.height < min_side)
    bad(std::string("needs at least ") + std::to_string(min_side) + " " + unit + " per side, got " +
        std::to_string(size.width) + "x" + std::to_string(size.height));
  if (size.width > 100 || size.height > 100)
    bad(std::string("at most 100 ") + unit + " per side, got " + std::to_string(size.width) + "x" +
        std::to_string(size.height));
  if (!(square_mm >= 1.0 && square_mm < 1000.0))
    bad("the square side must be in [1, 1000) mm, got " + shortNumber(square_mm));
  if (type == BoardType::Charuco) {
    if (!(marker_mm >= 0.5 && marker_mm < square_mm))
      bad("the marker side must be at least 0.5 mm and smaller than the square side, got " +
          shortNumber(marker_mm) + " mm for " + shortNumber(square_mm) + " mm squares");
    const DictionaryInfo* d = findDictionary(dictionary);
    if (!d) bad("unknown ArUco dictionary '" + dictionary + "' (e.g. DICT_4X4_50, DICT_5X5_100)");
    const int needed = size.area() / 2;
    if (d->markers < needed)
      bad(dictionary + " has " + std::to_string(d->markers) + " markers, the board needs " +
          std::to_string(needed));
  }
}

cv::Size BoardSpec::innerCorners() const {
  return type == BoardType::Chessboard ? size : cv::Size(size.width - 1, size.height - 1);
}

cv::Point3f BoardSpec::cornerPosition(int id) const {
  const int w = innerCorners().width;
  return {static_cast<float>((id % w) * square_mm), static_cast<float>((id / w) * square_mm), 0.f};
}

bool charucoSupported() {
#if defined(FJ_HAVE_ARUCO)
  return true;
#else
  return false;
#endif
}

BoardDetection detectBoard(const cv::Mat& image, const BoardSpec& spec, int min_charuco_corners) {
  BoardDetection out;
  const cv::Mat grey = toGrey8(image);

  if (spec.type == BoardType::Chessboard) {
    const cv::Size grid = spec.innerCorners();
    std::vector<cv::Point2f> corners;
    // The classic detector with cornerSubPix first (tens of ms on a clean view); when it fails on
    // an image that does look like a chessboard (cv::checkChessboard, a quick test for its quads),
    // the slower sector-based detector (about a second at 1024 px, more robust to blur and glare).
    // Images without a board are refused in a few ms.
    const bool looks_like_board = cv::checkChessboard(grey, grid);
    bool found = looks_like_board && cv::findChessboardCorners(grey, grid, corners,
                                                               cv::CALIB_CB_ADAPTIVE_THRESH |
                                                                   cv::CALIB_CB_NORMALIZE_IMAGE);
    if (found) {
      // The search window: a third of the smallest corner spacing, within 3..11 px.
      double spacing = 1e9;
      for (int r = 0; r < grid.height; ++r)
        for (int c = 0; c + 1 < grid.width; ++c)
          spacing =
              std::min(spacing, cv::norm(corners[static_cast<std::size_t>(r * grid.width + c + 1)] -
                                         corners[static_cast<std::size_t>(r * grid.width + c)]));
      const int win = std::clamp(static_cast<int>(spacing / 3.0), 3, 11);
      cv::cornerSubPix(
          grey, corners, {win, win}, {-1, -1},
          cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
    } else if (looks_like_board) {
      corners.clear();
      try {
        found = cv::findChessboardCornersSB(grey, grid, corners, cv::CALIB_CB_ACCURACY);
      } catch (const cv::Exception&) {
        found = false;
      }
    }
    if (!found || static_cast<int>(corners.size()) != grid.area()) {
      out.failure = "board_not_found";
      return out;
    }
    canonicalOrder(corners, grid, grey);
    out.found = true;
    out.image_points = std::move(corners);
    for (int i = 0; i < grid.area(); ++i) {
      out.ids.push_back(i);
      out.object_points.push_back(spec.cornerPosition(i));
    }
    return out;
  }

#if defined(FJ_HAVE_ARUCO)
  const DictionaryInfo* info = findDictionary(spec.dictionary);
  if (!info) {
    out.failure = "board_not_found";
    return out;
  }
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(info->id);
  const cv::Ptr<cv::aruco::CharucoBoard> board = cv::aruco::CharucoBoard::create(
      spec.size.width, spec.size.height, static_cast<float>(spec.square_mm),
      static_cast<float>(spec.marker_mm), dict);
  std::vector<int> marker_ids;
  std::vector<std::vector<cv::Point2f>> marker_corners, rejected;
  const cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  cv::aruco::detectMarkers(grey, dict, marker_corners, marker_ids, params, rejected);
  if (marker_ids.empty()) {
    out.failure = "board_not_found";
    return out;
  }
  cv::aruco::refineDetectedMarkers(grey, board, marker_corners, marker_ids, rejected);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, grey, board, corners, ids);
  if (static_cast<int>(ids.size()) < std::max(4, min_charuco_corners)) {
    out.failure = ids.empty() ? "board_not_found" : "too_few_corners";
    return out;
  }
  // OpenCV 4.6 leaves the interpolated corners about half a pixel up and left of the saddle
  // points (measured on rendered boards); a cornerSubPix pass on the chessboard corners themselves,
  // with a window well inside one square, removes that.
  {
    double spacing = 1e9;
    for (std::size_t a = 0; a < ids.size(); ++a)
      for (std::size_t b = a + 1; b < ids.size(); ++b)
        if (ids[b] == ids[a] + 1 &&
            ids[a] % spec.innerCorners().width != spec.innerCorners().width - 1)
          spacing = std::min(spacing, cv::norm(corners[a] - corners[b]));
    // Half the window: the white gap between a corner's squares and the markers beside it.
    const double gap = spacing < 1e8 ? 0.5 * spacing * (1.0 - spec.marker_mm / spec.square_mm) : 4;
    const int win = std::clamp(static_cast<int>(std::lround(gap)), 2, 11);
    cv::cornerSubPix(grey, corners, {win, win}, {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::EPS | cv::TermCriteria::COUNT, 100, 1e-4));
  }
  dropGridOutliers(corners, ids, spec.innerCorners());
  if (static_cast<int>(ids.size()) < std::max(4, min_charuco_corners)) {
    out.failure = "too_few_corners";
    return out;
  }
  out.found = true;
  out.image_points = std::move(corners);
  out.ids = std::move(ids);
  for (int id : out.ids) out.object_points.push_back(spec.cornerPosition(id));
  return out;
#else
  (void)min_charuco_corners;
  out.failure = "charuco_unsupported";
  return out;
#endif
}

}  // namespace fj::core
