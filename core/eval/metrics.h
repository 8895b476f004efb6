// The error measures of Iversen et al.'s evaluation (their figure 7) and the statistics built on
// them: distances, bins, percentiles, cumulative curves. Pure functions, no I/O.
//
// Units: "px" are image px of the evaluated frame (origin at the centre of the top-left pixel, x
// right, y down); "FW" are finger widths, i.e. px divided by the image's finger width (the label's
// finger_width_px when given, else the detector's estimate).
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "detector/types.h"

namespace fj::core {

// One scorable point of the hand: a finger joint (tip, DIP, PIP or MCP; the thumb's PIP is its IP
// joint) or one of the four gaps between neighbouring fingers.
struct PointSlot {
  bool is_gap = false;
  Finger finger = Finger::Thumb;  // joints only
  JointKind kind = JointKind::Tip;
  Gap gap = Gap::ThumbIndex;   // gaps only
  std::string_view name;       // "thumb_mcp", "index_pip", "thumb_ip", ..., "gap_ring_little"
  std::string_view kind_name;  // "mcp", "pip" (thumb IP included), "dip", "tip", "gap"
};

// The slots in report order: MCPs thumb..little, PIPs (thumb IP first), DIPs index..little, tips
// thumb..little, gaps thumb-index..ring-little.
inline constexpr int kPointSlotCount = 23;
const std::array<PointSlot, kPointSlotCount>& pointSlots();
std::optional<int> pointSlotIndex(std::string_view name);
// The kinds in report order: "mcp", "pip", "dip", "tip", "gap".
const std::array<std::string_view, 5>& pointKinds();

// Errors of one detected point against its truth (figure 7 of the paper).
struct PointError {
  double d_px = 0.0;  // Euclidean distance, >= 0
  double w_px = 0.0;  // along the finger vector: (detected - truth) . direction; > 0 means the
                      // detection lies further towards the fingertip than the truth
  double h_px = 0.0;  // across it: (detected - truth) . n with n = direction turned by +90 deg in
                      // image coordinates ((x, y) -> (-y, x)); > 0 to that side
  double d_fw = 0.0, w_fw = 0.0, h_fw = 0.0;  // the same divided by the finger width
};

// `direction` is the detected finger vector (base towards tip); it need not be unit length, and a
// zero vector is taken as (0, -1). The FW values are NaN unless `finger_width_px` > 0.
PointError pointError(cv::Point2d detected, cv::Point2d truth, cv::Point2d direction,
                      double finger_width_px);

// Percentile q in [0, 1] by linear interpolation between order statistics (q = 0.5 the median).
// NaN for an empty input.
double percentile(std::vector<double> values, double q);

struct MeanSd {
  int n = 0;
  double mean = 0.0;
  double sd = 0.0;  // sample standard deviation (n - 1); 0 for n < 2
};
MeanSd meanSd(const std::vector<double>& values);

// Shares (0..1) of |values| per bin: bin 0 is [0, edges[1]], bin i is (edges[i], edges[i+1]] and
// the last bin is beyond edges.back() (the paper's failure bin). `edges` starts at 0 and rises;
// the result has edges.size() entries. All zero for an empty input.
std::vector<double> absBinShares(const std::vector<double>& values,
                                 const std::vector<double>& edges);

// The project's bins: 5 px up to 30 px, and 0.1 FW up to 0.5 FW.
const std::vector<double>& pxBinEdges();  // {0, 5, 10, 15, 20, 25, 30}
const std::vector<double>& fwBinEdges();  // {0, 0.1, 0.2, 0.3, 0.4, 0.5}
// Labels of those bins ("0-5", "5-10", ..., ">30"; "0-0.1", ..., ">0.5"), for CSV headers.
std::vector<std::string> binLabels(const std::vector<double>& edges,
                                   const std::string& unit_suffix);

// Signed histogram for the w and h plots: `limit / step` bins on each side of zero covering
// [-limit, limit] (bin i is [-limit + i*step, -limit + (i+1)*step), the last one closed), as
// shares of all values; `failure` is the share with |v| > limit.
struct SignedHistogram {
  double limit = 0.0, step = 0.0;
  std::vector<double> shares;
  double failure = 0.0;
  int n = 0;
};
SignedHistogram signedHistogram(const std::vector<double>& values, double limit, double step);

// Share of |values| <= x for x = 0, step, 2 step, ..., max (a cumulative error distribution).
std::vector<cv::Point2d> cumulativeCurve(const std::vector<double>& values, double max,
                                         double step);

// Share (0..1) of |values| <= limit; NaN for an empty input.
double shareWithin(const std::vector<double>& values, double limit);

// Statistics of one error type over a set of points, in px and in FW.
struct ErrorStats {
  int n = 0;
  MeanSd px, fw;  // of the signed values (d is never negative)
  double median_abs_px = 0.0, p90_abs_px = 0.0, max_abs_px = 0.0;
  double median_abs_fw = 0.0, p90_abs_fw = 0.0, max_abs_fw = 0.0;
  std::vector<double> bins_px;  // absBinShares over pxBinEdges()
  std::vector<double> bins_fw;  // absBinShares over fwBinEdges()
  double within_30px = 0.0;     // shares of |e| <= 30 px, 0.25 FW, 0.5 FW
  double within_0_25fw = 0.0;
  double within_0_5fw = 0.0;
};
// `px` and `fw` hold the same points (fw may contain NaN where no finger width was known: those
// are left out of the FW statistics). Values are NaN where n == 0.
ErrorStats errorStats(const std::vector<double>& px, const std::vector<double>& fw);

// Maximum matching of points into boxes, each box used at most once (a point on the border is
// inside). Returns how many points can be placed in distinct boxes containing them.
int matchPointsToBoxes(const std::vector<cv::Point2d>& points,
                       const std::vector<cv::Rect2d>& boxes);

// Frame-to-frame consistency of one point over a sequence: `positions[i]` is the point in frame i
// or nullopt where it was not detected.
struct Jitter {
  int frames = 0;      // frames with the point
  double sd_px = 0.0;  // sqrt(sum |p - mean|^2 / (n - 1)): radial standard deviation
  double sd_x_px = 0.0, sd_y_px = 0.0;
  double max_step_px = 0.0;  // largest displacement between two adjacent frames that both have it
  int steps = 0;             // how many adjacent pairs had it
  cv::Point2d mean{0.0, 0.0};
};
Jitter jitter(const std::vector<std::optional<cv::Point2d>>& positions);

}  // namespace fj::core
