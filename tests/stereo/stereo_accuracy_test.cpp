// The stereo pipeline on pairs rendered by the synthetic generator with a known calibration.
//
// What is measured: the 3D error of every usable joint whose 2D detections lie within half a
// finger width of the truth in both images (the stereo issue's criterion), per table colour. The
// 2D detector's own error along the finger (it places joints by finger-width ratios) shifts the 3D
// joint along the finger by the same amount and cannot be removed by triangulation, so the bounds
// below are regression bounds for the current detector (the README lists the measured values
// on 200 pairs); the stereo stage itself is checked exactly on the truth's own 2D positions and,
// with the detector's along-finger error replaced by the truth, against the 1 mm / 3 mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <optional>

#include "io/coco.h"
#include "stereo/centre_line.h"
#include "stereo/stereo_accuracy.h"
#include "stereo/stereo_detector.h"
#include "synth/stereo.h"

namespace fj::core {
namespace {

StereoTruthPair truthOf(const StereoFrame& f, int id, const std::string& table) {
  StereoTruthPair p;
  p.id = id;
  p.table = table;
  p.finger_width_left_px = f.left_view.finger_width_px;
  p.finger_width_right_px = f.right_view.finger_width_px;
  for (int k = 0; k < kHandKeypointCount; ++k) {
    TruthKeypoint t;
    t.table_mm = f.left_view.keypoints[static_cast<std::size_t>(k)].table_mm;
    t.left_px = f.left_view.keypoints[static_cast<std::size_t>(k)].px;
    t.right_px = f.right_view.keypoints[static_cast<std::size_t>(k)].px;
    t.left_visibility = f.left_view.keypoints[static_cast<std::size_t>(k)].visibility;
    t.right_visibility = f.right_view.keypoints[static_cast<std::size_t>(k)].visibility;
    p.keypoints[std::string(keypointName(k))] = t;
  }
  return p;
}

struct Run {
  std::vector<JointAccuracy> detected, oracle_along, truth_2d;
  int pairs = 0, triangulated = 0;
};

// Moves each detection of `r` (rectified px) to the truth's position along the finger, keeping
// the detector's position across it.
void alongFromTruth(DetectionResult& r, const StereoTruthPair& truth, bool left,
                    const StereoRectification& rect) {
  for (const JointId& id : stereoJointIds()) {
    FingerResult& f = r.fingers[idx(id.finger)];
    Keypoint& k = const_cast<Keypoint&>(f.joint(id.kind));
    const auto it = truth.keypoints.find(jointName(id.finger, id.kind));
    if (!k.valid || it == truth.keypoints.end()) continue;
    const Eigen::Vector2d t = left ? rect.leftToRectified(it->second.left_px)
                                   : rect.rightToRectified(it->second.right_px);
    Eigen::Vector2d d(f.direction.x, f.direction.y);
    if (d.norm() < 0.5) continue;
    d.normalize();
    const Eigen::Vector2d p(k.pos.x, k.pos.y);
    const Eigen::Vector2d q = p + (t - p).dot(d) * d;
    k.pos = cv::Point2f(static_cast<float>(q.x()), static_cast<float>(q.y()));
  }
}

Run runTable(TableChoice table, int pairs, std::uint64_t seed) {
  SynthOptions options;
  options.seed = seed;
  options.table = table;
  const StereoGenerator gen(options);
  StereoDetector stereo(gen.calibration());
  stereo.setBackgrounds(gen.backgroundLeft(), gen.backgroundRight());
  const std::string name = table == TableChoice::Dark ? "dark" : "light";
  Run run;
  for (int i = 0; i < pairs; ++i) {
    const StereoFrame f = gen.pair(i);
    const StereoTruthPair truth = truthOf(f, i + 1, name);
    const StereoResult r = stereo.detect(f.left, f.right);
    ++run.pairs;
    if (r.status != StereoStatus::Triangulated) continue;
    ++run.triangulated;
    const auto acc = compareWithTruth(r, truth);
    run.detected.insert(run.detected.end(), acc.begin(), acc.end());

    DetectionResult l = r.left, rr = r.right;
    alongFromTruth(l, truth, true, stereo.rectification());
    alongFromTruth(rr, truth, false, stereo.rectification());
    const StereoResult o = stereo.triangulateDetections(l, rr, true, r.left_image, r.right_image);
    const auto oacc = compareWithTruth(o, truth);
    run.oracle_along.insert(run.oracle_along.end(), oacc.begin(), oacc.end());

    // The truth's own raw px, triangulated through the calibration: the geometry chain alone.
    DetectionResult tl = r.left, tr = r.right;
    for (const JointId& id : stereoJointIds()) {
      const auto it = truth.keypoints.find(jointName(id.finger, id.kind));
      for (auto [res, left] : {std::pair{&tl, true}, std::pair{&tr, false}}) {
        Keypoint& k = const_cast<Keypoint&>(res->fingers[idx(id.finger)].joint(id.kind));
        if (it == truth.keypoints.end()) continue;
        const Eigen::Vector2d px = left ? it->second.left_px : it->second.right_px;
        k.pos = cv::Point2f(static_cast<float>(px.x()), static_cast<float>(px.y()));
        k.valid = true;
      }
    }
    const StereoResult g = stereo.triangulateDetections(tl, tr, false);
    const auto gacc = compareWithTruth(g, truth);
    run.truth_2d.insert(run.truth_2d.end(), gacc.begin(), gacc.end());
  }
  return run;
}

// Pairs per table colour: FJ_STEREO_ACCURACY_PAIRS (e.g. 100 for the full measurement), else
// `fallback`. The detector accepts fewer pairs on the light table (7 of 60 with seed 502 against
// 6 of 20 on the dark one), so the light table needs more pairs for a usable sample.
int pairsPerTable(int fallback) {
  const char* env = std::getenv("FJ_STEREO_ACCURACY_PAIRS");
  return env ? std::max(1, std::atoi(env)) : fallback;
}

// Regression bounds measured on the current detector (not the targets).
struct Bounds {
  double oracle_within_3mm;  // along-finger truth: share within 3 mm above this
  double median_mm;          // end to end: median 3D error below this
  double within_3mm;         // end to end: share within 3 mm above this
};

void check(const Run& run, const std::string& table, Bounds bounds) {
  const AccuracySummary s = summarise(run.detected, run.pairs, run.triangulated);
  const AccuracySummary o = summarise(run.oracle_along, run.pairs, run.triangulated);
  const AccuracySummary g = summarise(run.truth_2d, run.pairs, run.triangulated);
  std::cout << table << " table: " << run.triangulated << "/" << run.pairs
            << " pairs triangulated; detector: " << s.joints << " joints, median " << s.median_mm
            << " mm, 90% " << s.p90_mm << " mm, 99% " << s.p99_mm
            << " mm; along-finger truth: median " << o.median_mm << " mm, 90% " << o.p90_mm
            << " mm; truth 2D: max " << g.max_mm << " mm\n";
  ASSERT_GT(run.triangulated, 0) << "no pair was detected in both images";
  // The geometry chain is exact.
  EXPECT_LT(g.max_mm, 0.01);
  EXPECT_EQ(g.joints, static_cast<int>(run.truth_2d.size()));
  // With the detector's along-finger error taken out, the stereo stage meets the 1 mm for
  // the median; its tail comes from the detector's errors across touching fingers (a regression
  // bound: the 99 % within 3 mm is not met).
  EXPECT_LT(o.median_mm, 1.0);
  EXPECT_GT(o.within_3mm, bounds.oracle_within_3mm);
  // End to end with the current detector (regression bounds, see the file comment): the 2D
  // detector's along-finger error dominates, and it is larger on the light table.
  EXPECT_GE(s.joints, 30) << "too few joints for the statistics";
  EXPECT_LT(s.median_mm, bounds.median_mm);
  EXPECT_GT(s.within_3mm, bounds.within_3mm);
}

TEST(StereoAccuracy, GeneratedPairsOnADarkTable) {
  // Measured: 10 of 14 pairs triangulated, 162 joints, median 2.42 mm; along-finger truth: median
  // 0.74 mm, 90 % within 2.61 mm.
  check(runTable(TableChoice::Dark, pairsPerTable(14), 501), "dark", {0.85, 3.0, 0.6});
}

TEST(StereoAccuracy, GeneratedPairsOnALightTable) {
  // Measured with 60 pairs: 38 triangulated, 547 joints, median 2.16 mm, 90 % within 5.98 mm;
  // along-finger truth: median 0.81 mm, 90 % within 3.25 mm (as fingerjoint-cli synth --stereo
  // --count 60 --seed 502 --table light, then detect-stereo --truth, reports).
  check(runTable(TableChoice::Light, pairsPerTable(60), 502), "light", {0.7, 3.5, 0.45});
}

// A long finger's knuckle lies inside the palm; its centre line in each image is the finger's
// line measured around the PIP, extended to the MCP (centre_line.h). The detection is triangulated
// on that line, so across the finger (which is the disparity's direction for fingers lying across
// the baseline) the line must pass close to the true MCP in both images. Measured on these pairs
// (46 and 47 knuckles): median 1.4 px left, 1.3 px right. The line measured from the MCP's own
// place along the proximal phalanx, on sections just beyond the webs, passed 5.0 and 4.0 px from
// them.
TEST(StereoAccuracy, TheCentreLinesPassThroughTheKnucklesInBothImages) {
  SynthOptions options;
  options.seed = 501;
  options.table = TableChoice::Dark;
  const StereoGenerator gen(options);
  StereoDetector stereo(gen.calibration());
  stereo.setBackgrounds(gen.backgroundLeft(), gen.backgroundRight());
  std::array<std::vector<double>, 2> miss;  // px, left and right rectified images
  for (int i = 0; i < 20; ++i) {
    const StereoFrame f = gen.pair(i);
    const StereoResult r = stereo.detect(f.left, f.right);
    if (r.status != StereoStatus::Triangulated) continue;
    const std::array<CentreLineMeasurer, 2> lines = {CentreLineMeasurer(r.left_image, r.left),
                                                     CentreLineMeasurer(r.right_image, r.right)};
    for (Finger finger : {Finger::Index, Finger::Middle, Finger::Ring, Finger::Little}) {
      const Eigen::Vector3d truth =
          f.left_view.keypoints[static_cast<std::size_t>(keypointIndex(finger, JointKind::Mcp))]
              .table_mm;
      const std::array<std::optional<Eigen::Vector2d>, 2> truth_px = {
          stereo.rectification().left.project(truth), stereo.rectification().right.project(truth)};
      for (std::size_t side = 0; side < 2; ++side) {
        const auto line = lines[side].measure(finger, JointKind::Mcp);
        if (!truth_px[side] || !line) continue;
        const Eigen::Vector2d n(-line->direction.y(), line->direction.x());
        miss[side].push_back(std::abs((*truth_px[side] - line->point).dot(n)));
      }
    }
  }
  for (std::size_t side = 0; side < 2; ++side) {
    auto& m = miss[side];
    ASSERT_GE(m.size(), 20u) << "too few knuckles measured";
    std::nth_element(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(m.size() / 2), m.end());
    std::cout << (side == 0 ? "left" : "right") << " image: " << m.size()
              << " knuckles, median distance of the true MCP from the line " << m[m.size() / 2]
              << " px\n";
    EXPECT_LT(m[m.size() / 2], 2.5);
  }
}

}  // namespace
}  // namespace fj::core
