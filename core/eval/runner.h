// Running the detector over a labelled dataset: the Qt-free controller behind `fingerjoint-cli
// eval` (and later the GUI's evaluation view, which turns the progress callback into signals).
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "detector/detector_options.h"
#include "eval/evaluation.h"
#include "eval/inputs.h"
#include "io/coco.h"

namespace fj::core {

struct EvalConfig {
  std::filesystem::path labels;                     // COCO keypoints JSON
  std::optional<std::filesystem::path> images_dir;  // default: <labels folder>/images if it exists,
                                                    // else the labels folder
  std::optional<std::filesystem::path> background;  // one empty-table frame for every image
  std::optional<std::filesystem::path> options_file;  // detector options (YAML)
  bool verify = true;                                 // false: verification switched off
  std::optional<std::filesystem::path> boxes;         // boxes.json: fingertip boxes, all its images
  std::optional<std::filesystem::path> subjects;      // HandInfo.csv: subject of every image
  std::optional<std::filesystem::path> backgrounds_dir;  // <dir>/<subject>.png empty-table frames
  bool sequence = false;  // the images are one sequence of a still hand: report jitter. Also
                          // switched on by "sequence": true in the labels' top level or its info
  int worst_count = 10;
  // Per-image fields of the labels to split the results by besides subject, hand and table (e.g.
  // "mcp_annotators"): a string, number or boolean, or an array of them (joined with "+").
  std::vector<std::string> split_by;
};

struct EvalRun {
  EvalConfig config;
  std::filesystem::path images_dir;  // resolved
  bool sequence = false;             // resolved (flag or labels)
  DetectorOptions options;
  CocoDataset labels;
  std::string boxes_source;  // boxes file, "labels" or empty
  std::vector<ImageEval>
      images;  // labels order then boxes-only images; file-name order for a sequence
  EvalSummary summary;
};

// Called after each image: images done, total, the file just processed.
using EvalProgress = std::function<void(int, int, const std::string&)>;

// Loads and checks every input first and throws Error naming the file and field for anything that
// makes the run impossible: labels, boxes or subjects file unreadable or invalid, a labels file
// listing no image, an options file, the images folder, the global background or the backgrounds
// folder missing. Per-image problems (missing or
// unreadable image, size other than labelled, background not found) are recorded in the image and
// counted; they never throw. Runs single-threaded with one Detector.
EvalRun runEvaluation(const EvalConfig& config, const EvalProgress& progress = {});

// Recomputes `run.summary` from `run.images` (e.g. after changing worst_count).
void summariseRun(EvalRun& run);

}  // namespace fj::core
