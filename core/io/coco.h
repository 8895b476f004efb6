// COCO keypoints JSON with the 21-point hand layout: the project's dataset and label format, read
// and written by the labelling tool, the evaluation and the synthetic generator, and by CVAT,
// mmpose and other tools. Fields this module does not know are kept and written back unchanged.
#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "detector/types.h"

namespace fj::core {

// wrist, thumb_cmc, thumb_mcp, thumb_ip, thumb_tip, then mcp, pip, dip, tip of index..little.
inline constexpr int kHandKeypointCount = 21;
std::string_view keypointName(int index);
std::optional<int> keypointIndex(std::string_view name);
// Index of a finger's joint in the layout; the thumb's Pip is its IP joint and it has no Dip (-1).
int keypointIndex(Finger finger, JointKind kind);
// The layout's skeleton as pairs of indices (0-based), for drawing. Files get it 1-based, as COCO
// defines the category's "skeleton".
const std::vector<std::pair<int, int>>& handSkeleton();

// COCO visibility: 0 not labelled, 1 labelled but occluded or estimated, 2 visible.
struct LabelledPoint {
  cv::Point2d pos{0.0, 0.0};  // image px, origin at the centre of the top-left pixel
  int visibility = 0;
  bool labelled() const { return visibility > 0; }
};

struct ImageLabels {
  long long id = 0;
  std::string file_name;  // relative to the images folder
  int width = 0, height = 0;
  std::array<LabelledPoint, kHandKeypointCount> keypoints{};
  // Extra per-image fields of the project (all optional).
  std::optional<std::string> subject_id;
  std::optional<std::string> hand;        // "left" / "right"
  std::optional<std::string> table;       // e.g. "white", "dark", "light"
  std::optional<std::string> background;  // empty-table frame, relative to the images folder
  std::optional<double> finger_width_px;  // the unit of finger widths (FW) for this image
  std::array<LabelledPoint, kGapCount>
      gaps{};  // thumb_index, index_middle, middle_ring, ring_little
  std::vector<cv::Rect2d> fingertip_boxes;
  // Written by the labelling tool (all optional; other tools keep or ignore them).
  std::optional<std::string> notes;  // the annotator's free text ("notes")
  bool flagged = false;              // marked for review ("flagged": true; absent when false)
  // The two clicks that measured finger_width_px, image px ("finger_width_line": [[x, y], [x, y]]).
  std::optional<std::array<cv::Point2d, 2>> finger_width_line;
  // Keypoints the annotator decided are not in the image (amputated, outside the view): visibility
  // 0 like an unlabelled point, but a decision rather than a gap. Stored in the annotation as
  // "absent_keypoints": [names]; a keypoint cannot be both labelled and absent.
  std::array<bool, kHandKeypointCount> absent{};
  // Everything else, kept verbatim: unknown fields of the image and of its annotation.
  nlohmann::ordered_json extra_image = nlohmann::ordered_json::object();
  nlohmann::ordered_json extra_annotation = nlohmann::ordered_json::object();
  bool has_annotation = false;             // an annotation object exists for this image
  std::optional<long long> annotation_id;  // its id as read (new annotations get fresh ids)

  int labelledCount() const;
  int absentCount() const;
};

struct CocoDataset {
  std::vector<ImageLabels> images;
  // Top-level fields other than images/annotations/categories (info, licenses, ...), and the
  // category object itself when it carries extra fields.
  nlohmann::ordered_json extra_top = nlohmann::ordered_json::object();
  nlohmann::ordered_json category = nlohmann::ordered_json::object();

  // Parses and validates. Throws Error(InvalidLabels, <subject>, message) where the message names
  // the image (file name or id) and the field that is wrong; Error(FileNotFound/...) from reading.
  static CocoDataset load(const std::filesystem::path& path);
  static CocoDataset fromJson(const std::string& text, const std::string& subject);
  // Serialises (2-space indented) and writes atomically. Throws Error(WriteFailed). The output
  // always has the sections COCO tools expect ("info", "licenses", "images", "annotations",
  // "categories"); the category lists the 21-point layout with its 1-based "skeleton".
  void save(const std::filesystem::path& path) const;
  std::string toJson() const;

  ImageLabels* find(std::string_view file_name);
  const ImageLabels* find(std::string_view file_name) const;
};

}  // namespace fj::core
