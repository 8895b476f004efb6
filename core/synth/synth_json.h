// JSON files of the synthetic data sets.
//
// labels.json (mono): COCO keypoints in exactly the layout of ../shared/data/11k_dorsal/labels.json
// (info, images, annotations, categories; 21-point hand, visibility 0/1/2), with the synthetic
// extras, built as a CocoDataset (core/io/coco.h) that writes it.
//
// truth.json (stereo): per pair every keypoint's 3D position (table mm) and its 2D position and
// visibility in both images, the gaps per image, and per calibration board its pose and corners.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/coco.h"
#include "synth/generator.h"
#include "synth/stereo.h"

namespace fj::core {

// One image of a mono data set.
struct SynthLabelEntry {
  int id = 1;              // 1-based
  std::string file_name;   // relative to DIR/images
  std::string background;  // relative to labels.json (as in ../shared/data), e.g. "backgrounds/0001.png"
  std::string subject_id;  // one subject per hand (a still sequence shares one)
  cv::Size size;
  int frame_index = 0;  // index given to the generator
  SynthTruth truth;
};

struct SynthRunInfo {
  std::uint64_t seed = 1;
  std::string mode = "mono";  // mono, sequence, stereo
  cv::Size image_size;
  std::string table = "mixed";
  double motion_blur_probability = 0.0;
  double noise_sigma = 2.0;
};

// The 21 keypoint names and the skeleton of the COCO category "hand" (as in the 11k labels).

// The labels.json document. Image px rounded to 0.001 px, mm to 0.001 mm.
CocoDataset cocoLabels(const std::vector<SynthLabelEntry>& entries,
                                  const SynthRunInfo& run);

struct StereoPairEntry {
  int id = 1;
  std::string left, right;  // relative to DIR
  StereoFrame frame;        // images are not written into the JSON
};
struct BoardEntry {
  std::string left, right;  // relative to DIR
  BoardView view;
};

// The truth.json document of a stereo run. Rounded to 0.0001 px and 0.0001 mm.
nlohmann::ordered_json stereoTruth(const std::vector<StereoPairEntry>& pairs,
                                   const std::vector<BoardEntry>& boards, const SynthRunInfo& run,
                                   const std::string& calibration_file,
                                   const std::string& background_left,
                                   const std::string& background_right);

}  // namespace fj::core
