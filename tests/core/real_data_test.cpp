// The detector on the real labelled photos in ../shared/data (11k Hands, white table without a
// background frame; the same hands on a dark table with each subject's empty-table frame). Prints
// the share of fingertips inside the person-drawn nail boxes, and per joint the share within 0.5
// and 0.25 finger widths (FW, the labelled middle-finger width) of the labels. It asserts only a
// sanity floor far below what the detector reaches: it proves the path works and shows the
// numbers, it is not the evaluation. The folder comes from the FJ_DATA_DIR environment variable,
// else the FJ_DATA_DIR compile definition (the CMake cache variable); absent, the test skips.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "detector/detector.h"
#include "detector/image_io.h"
#include "io/coco.h"

namespace fj::core {
namespace {

namespace fs = std::filesystem;

fs::path dataDir() {
  if (const char* env = std::getenv("FJ_DATA_DIR"); env && *env) return env;
  return FJ_DATA_DIR;
}

struct Share {
  int n = 0, half = 0, quarter = 0;
  void add(double d_fw) {
    ++n;
    half += d_fw <= 0.5;
    quarter += d_fw <= 0.25;
  }
  double pct(int k) const { return n ? 100.0 * k / n : 0.0; }
};

struct SetResult {
  int tips = 0, tips_in_box = 0, images = 0, detected = 0;
  std::map<std::string, Share> joints;  // "index_pip", ..., "gap_index_middle"
  Share mcp_pip;
};

bool inBox(cv::Point2f p, const nlohmann::json& b) {
  const double x = b[0], y = b[1], w = b[2], h = b[3];
  return p.x >= x && p.x <= x + w && p.y >= y && p.y <= y + h;
}

// subject id per image file, from HandInfo.csv (id,...,imageName,...).
std::map<std::string, std::string> subjects(const fs::path& csv) {
  std::map<std::string, std::string> out;
  std::ifstream f(csv);
  std::string line;
  std::getline(f, line);
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string t;
    while (std::getline(ss, t, ',')) c.push_back(t);
    if (c.size() > 7) out[c[7]] = c[0];
  }
  return out;
}

SetResult runSet(const fs::path& root, bool with_background) {
  SetResult res;
  nlohmann::json boxes;
  std::ifstream(root / "boxes.json") >> boxes;
  const CocoDataset labels = CocoDataset::load(root / "labels.json");
  const auto subject = subjects(root / "HandInfo.csv");
  Detector det;
  std::string current_bg;
  const std::array<std::string, 5> names = {"thumb", "index", "middle", "ring", "little"};
  const std::array<std::string, 4> gap_names = {"thumb_index", "index_middle", "middle_ring",
                                                "ring_little"};
  for (const auto& [file, file_boxes] : boxes.items()) {
    if (with_background) {
      const auto it = subject.find(file);
      if (it == subject.end()) continue;
      const fs::path bg = root / "backgrounds" / (it->second + ".png");
      if (bg.string() != current_bg) det.setBackground(loadImage(bg)), current_bg = bg.string();
    }
    const DetectionResult r = det.detect(loadImage(root / "images" / file));
    ++res.images;
    res.detected += r.status == Status::Detected;
    res.tips += static_cast<int>(file_boxes.size());
    if (r.hasJoints()) {  // each tip matched to one box it falls in (boxes are in no order)
      std::vector<bool> used(file_boxes.size(), false);
      for (const FingerResult& f : r.fingers)
        for (std::size_t b = 0; b < file_boxes.size(); ++b)
          if (!used[b] && inBox(f.tip.pos, file_boxes[b])) {
            used[b] = true, ++res.tips_in_box;
            break;
          }
    }
    const ImageLabels* lab = labels.find(file);
    if (!lab || !lab->finger_width_px) continue;
    const double fw = *lab->finger_width_px;
    auto dist = [&](cv::Point2f p, const LabelledPoint& l) {
      return r.hasJoints() ? cv::norm(cv::Point2d(p) - l.pos) / fw : 1e9;
    };
    for (int f = 0; f < kFingerCount; ++f)
      for (const auto& [kind, key] : {std::pair{JointKind::Pip, "pip"}, {JointKind::Mcp, "mcp"}}) {
        const LabelledPoint& l = lab->keypoints[keypointIndex(static_cast<Finger>(f), kind)];
        if (!l.labelled()) continue;
        const double d = dist(r.fingers[f].joint(kind).pos, l);
        res.joints[names[f] + "_" + key].add(d);
        res.mcp_pip.add(d);
      }
    for (int g = 0; g < kGapCount; ++g)
      if (lab->gaps[g].visibility == 2)
        res.joints["gap_" + gap_names[g]].add(dist(r.gaps[g].pos, lab->gaps[g]));
  }
  return res;
}

void print(const std::string& name, const SetResult& s) {
  std::printf("\n%s: %d images, %d detected; tips in nail boxes %.1f%% (%d/%d)\n", name.c_str(),
              s.images, s.detected, 100.0 * s.tips_in_box / std::max(1, s.tips), s.tips_in_box,
              s.tips);
  for (const auto& [joint, sh] : s.joints)
    std::printf("  %-18s n=%2d  <=0.5 FW %5.1f%%  <=0.25 FW %5.1f%%\n", joint.c_str(), sh.n,
                sh.pct(sh.half), sh.pct(sh.quarter));
  std::printf("  MCP+PIP            n=%d  <=0.5 FW %5.1f%%  <=0.25 FW %5.1f%%\n", s.mcp_pip.n,
              s.mcp_pip.pct(s.mcp_pip.half), s.mcp_pip.pct(s.mcp_pip.quarter));
}

TEST(RealData, ElevenKHandsOnBothTables) {
  const fs::path dir = dataDir();
  if (!fs::exists(dir / "11k_dorsal" / "labels.json"))
    GTEST_SKIP() << "real photos not found in " << dir
                 << " (set FJ_DATA_DIR or the CMake cache variable FJ_DATA_DIR)";
  for (const auto& [set, bg] : {std::pair{"11k_dorsal", false}, {"11k_dorsal_darktable", true}}) {
    const fs::path root = dir / set;
    if (!fs::exists(root / "labels.json")) {
      std::printf("\n%s: not found, skipped\n", set);
      continue;
    }
    const SetResult s = runSet(root, bg);
    print(set, s);
    ASSERT_GT(s.images, 0);
    // Sanity floors only, far below the detector's numbers.
    EXPECT_GT(100.0 * s.tips_in_box / s.tips, 60.0) << set;
    EXPECT_GT(s.mcp_pip.pct(s.mcp_pip.half), 40.0) << set;
  }
}

}  // namespace
}  // namespace fj::core
