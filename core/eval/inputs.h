// The side files of an evaluation besides the COCO labels: person-drawn fingertip boxes
// (boxes.json), the subject table of the 11k Hands set (HandInfo.csv), and where each image's
// empty-table frame is found.
#pragma once

#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/coco.h"

namespace fj::core {

// {"Hand_0000002.jpg": [[x, y, w, h], ... five boxes], ...}: a box around each fingernail, in
// image px, not in finger order. Images keep the file's order.
struct FingertipBoxes {
  std::vector<std::string> files;
  std::map<std::string, std::vector<cv::Rect2d>> boxes;

  // Throws Error(InvalidLabels) naming the file, the image and the entry that is wrong
  // (not an object, a box that is not four numbers, a negative size); Error(FileNotFound, ...)
  // from reading.
  static FingertipBoxes load(const std::filesystem::path& path);
  static FingertipBoxes fromJson(const std::string& text, const std::string& subject);
};

// HandInfo.csv of the 11k Hands dataset: one row per image with at least the columns `id` (the
// subject) and `imageName`; `aspectOfHand` ("dorsal left", ...) is used for the hand side when
// present. Quoted fields are not supported (the dataset has none).
struct SubjectTable {
  struct Row {
    std::string subject_id;
    std::optional<std::string> hand;  // "left" / "right"
  };
  std::map<std::string, Row> by_image;

  // Throws Error(InvalidLabels) naming the file and the missing column or the bad line.
  static SubjectTable load(const std::filesystem::path& path);
  static SubjectTable fromCsv(const std::string& text, const std::string& subject);
  const Row* find(const std::string& image_name) const;
};

// Where the empty-table frame of one image comes from.
struct BackgroundChoice {
  enum class Source { Estimated, Global, LabelField, SubjectFolder };
  Source source = Source::Estimated;
  std::filesystem::path path;  // empty for Estimated
  std::string error;           // non-empty: a background was named but is not there
};

struct BackgroundRules {
  std::optional<std::filesystem::path> global;       // --background: the one frame for all images
  std::filesystem::path labels_dir;                  // folder of the labels file
  std::filesystem::path images_dir;                  // folder of the images
  std::optional<std::filesystem::path> subject_dir;  // --backgrounds DIR: DIR/<subject>.png
};

// In order: the global frame; else the image's `background` field, tried relative to the labels
// file's folder and then to the images folder (absolute paths as they are); else
// subject_dir/<subject_id>.png when a subject is known; else the table is estimated from the image.
// A named frame that exists in none of the places gives `error` naming the places tried.
BackgroundChoice chooseBackground(const BackgroundRules& rules,
                                  const std::optional<std::string>& label_field,
                                  const std::optional<std::string>& subject_id);

std::string_view toString(BackgroundChoice::Source s);

}  // namespace fj::core
