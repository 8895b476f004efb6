// The frames the benchmark measures the detector on.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fj::bench {

struct BenchFrame {
  std::string name;    // e.g. "Hand_0000003.png"
  cv::Mat frame;       // BGR8
  cv::Mat background;  // BGR8 empty-table frame of the same size; empty: the table is estimated
  std::string source;  // how it was made, for the benchmark's label
};

// The real photos (FJ_DATA_DIR environment variable, else the compiled-in default ../shared/data).
std::filesystem::path dataDir();

// A frame of `size` with a hand on a table and its empty-table frame. Today: a real photo of the
// dark-table set and its subject's background, scaled to `size`, or a drawn hand when the photos
// are absent. When the synthetic generator (core/synth) lands, this is the one function to switch
// over to it.
BenchFrame makeSizedFrame(cv::Size size);

// Every image of one real set: "11k_dorsal_darktable" (with its per-subject backgrounds) or
// "11k_dorsal" (no background: the table is estimated). Empty when the set is absent.
std::vector<BenchFrame> realPhotos(const std::string& set);

}  // namespace fj::bench
