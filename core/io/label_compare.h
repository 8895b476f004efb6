// Comparing two labellings of the same images: a second annotator's labels file, or the detector's
// result. Used by `fingerjoint-cli compare-labels` and by the labelling tool's compare view.
// Distances are image px; "FW" distances are divided by the image's finger width (the width of the
// middle finger across its PIP), the unit the project reports accuracy in.
#pragma once

#include <array>
#include <limits>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "detector/detection_result.h"
#include "io/coco.h"

namespace fj::core {

// One keypoint of one image in both labellings.
struct PointComparison {
  bool in_a = false, in_b = false;       // labelled (visibility > 0) in A / in B
  cv::Point2d a{0.0, 0.0}, b{0.0, 0.0};  // image px
  double error_px = std::numeric_limits<double>::quiet_NaN();  // |a - b| when both labelled
  double error_fw = std::numeric_limits<double>::quiet_NaN();  // error_px / finger width
  bool compared() const { return in_a && in_b; }
};

struct ImageComparison {
  std::string file_name;         // as in A
  double finger_width_px = 0.0;  // A's finger width, else B's; 0 when neither has one
  std::array<PointComparison, kHandKeypointCount> points{};

  int comparedCount() const;
  double meanErrorPx() const;  // over compared points; NaN when none
  double maxErrorPx() const;   // NaN when none
};

// Statistics of one keypoint (or of all of them) over the images in both files.
struct JointSummary {
  int n = 0;     // points labelled in both
  int n_fw = 0;  // of those, on images with a finger width
  double mean_px = 0.0, max_px = 0.0;
  double mean_fw = 0.0, max_fw = 0.0;  // over the n_fw points; 0 when n_fw == 0
  int only_a = 0, only_b = 0;          // labelled in one file only
  std::string worst_image;             // where max_px occurs
  bool empty() const { return n == 0 && only_a == 0 && only_b == 0; }
};

struct LabelComparison {
  std::vector<ImageComparison> images;            // images found in both, in A's order
  std::vector<std::string> only_in_a, only_in_b;  // images listed in one file only
  std::array<JointSummary, kHandKeypointCount> joints{};
  JointSummary overall;
};

// Compares two labellings of one image (the file names are not checked).
ImageComparison compareImages(const ImageLabels& a, const ImageLabels& b);

// Matches images by file name; where a name has no exact match, by its base name without folders
// and extension when that is unique (so "Hand_1.jpg" matches "images/Hand_1.png").
LabelComparison compareLabels(const CocoDataset& a, const CocoDataset& b);

// The detector's joints as labels of the image `like` (its id, name, size and metadata are kept,
// its keypoints replaced): tip, DIP, PIP/IP and MCP of every finger that carries joints, with
// visibility 2; wrist and thumb CMC are not detected (0). finger_width_px is kept from `like` when
// it has one, else the detector's estimate.
ImageLabels labelsFromDetection(const DetectionResult& result, const ImageLabels& like);

// True when `root` is the document written by `fingerjoint-cli detect` ({"version", "images"
// with "fingers"}) rather than a COCO file.
bool isDetectionDocument(const nlohmann::ordered_json& root);

// Reads a labels file: COCO keypoints JSON, or the detection JSON of `fingerjoint-cli detect`
// (each entry becomes an image named by the base name of its "file"). Throws Error(InvalidLabels /
// FileNotFound / ...) naming the file.
CocoDataset loadLabelsOrDetections(const std::string& path);

// {"a", "b", "images_compared", "only_in_a", "only_in_b", "joints": [{"name", "n", "mean_px",
// "max_px", "mean_fw", "max_fw", "only_a", "only_b", "worst_image"}], "overall": {...},
// "images": [{"file_name", "finger_width_px", "points": {name: {"error_px", "error_fw"}}}]}.
// Values are rounded to 0.001.
nlohmann::ordered_json comparisonToJson(const LabelComparison& c, const std::string& a_name,
                                        const std::string& b_name);

// A fixed-width table for the terminal: one row per keypoint labelled in either file, then "all".
std::string comparisonTable(const LabelComparison& c);

}  // namespace fj::core
