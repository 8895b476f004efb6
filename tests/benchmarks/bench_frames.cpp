#include "bench_frames.h"

#include <cstdlib>
#include <map>
#include <opencv2/imgproc.hpp>

#include "detector/errors.h"
#include "detector/image_io.h"
#include "drawn_hand.h"
#include "eval/inputs.h"
#include "io/coco.h"

namespace fj::bench {

namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("FJ_DATA_DIR")) return env;
  return FJ_DATA_DIR;
}

BenchFrame makeSizedFrame(cv::Size size) {
  // A photo the current detector accepts, so that every stage runs.
  const fs::path set = dataDir() / "11k_dorsal_darktable";
  const fs::path photo = set / "images" / "Hand_0000003.png";
  const fs::path table = set / "backgrounds" / "0000000.png";
  BenchFrame out;
  out.name = std::to_string(size.width) + "x" + std::to_string(size.height);
  std::error_code ec;
  if (fs::exists(photo, ec) && fs::exists(table, ec)) {
    try {
      // Photo and background are scaled alike, so their difference stays a hand on a table (the
      // sensor noise is smoothed or enlarged with them).
      cv::resize(core::loadImage(photo), out.frame, size, 0, 0, cv::INTER_CUBIC);
      cv::resize(core::loadImage(table), out.background, size, 0, 0, cv::INTER_CUBIC);
      out.source = "real photo Hand_0000003 scaled";
      return out;
    } catch (const core::Error&) {
      // fall through to the drawn hand
    }
  }
  test::HandPose pose;
  pose.size = size;
  const test::DrawnHand h = test::drawHand(pose);
  out.frame = h.image;
  out.background = h.background;
  out.source = "drawn hand (no real photos)";
  return out;
}

std::vector<BenchFrame> realPhotos(const std::string& name) {
  const fs::path set = dataDir() / name;
  std::vector<BenchFrame> frames;
  std::error_code ec;
  if (!fs::exists(set / "boxes.json", ec)) return frames;
  // boxes.json lists every image of the set (labels.json only a subset).
  const core::FingertipBoxes all = core::FingertipBoxes::load(set / "boxes.json");
  std::optional<core::SubjectTable> subjects;
  const bool with_backgrounds = fs::is_directory(set / "backgrounds", ec);
  if (with_backgrounds) subjects = core::SubjectTable::load(set / "HandInfo.csv");
  std::map<std::string, cv::Mat> tables;  // one shared frame per subject
  for (const std::string& file : all.files) {
    BenchFrame f;
    f.name = file;
    f.frame = core::loadImage(set / "images" / file);
    if (subjects)
      if (const auto* row = subjects->find(file)) {
        cv::Mat& t = tables[row->subject_id];
        if (t.empty()) t = core::loadImage(set / "backgrounds" / (row->subject_id + ".png"));
        f.background = t;
      }
    f.source = name;
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace fj::bench
