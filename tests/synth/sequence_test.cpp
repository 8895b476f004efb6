#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "synth/generator.h"
#include "test_util.h"

namespace fj::core {
namespace {

using test::identical;

TEST(StillSequence, OnlyNoiseAndSubMillimetreTremorChange) {
  SynthOptions o;
  o.image_size = {640, 480};
  o.seed = 5;
  const StillSequence seq(o, 0);
  const SynthFrame f0 = seq.frame(0);
  double max_move = 0.0;
  for (int i = 1; i < 8; ++i) {
    const SynthFrame f = seq.frame(i);
    EXPECT_FALSE(identical(f.image, f0.image));
    EXPECT_EQ(f.truth.side, f0.truth.side);
    for (int k = 0; k < kHandKeypointCount; ++k)
      max_move = std::max(
          max_move,
          (f.truth.view.keypoints[k].table_mm - f0.truth.view.keypoints[k].table_mm).norm());
    EXPECT_FALSE(f.truth.motion_blur);
  }
  EXPECT_GT(max_move, 0.01);  // the hand trembles ...
  EXPECT_LT(max_move, 1.0);   // ... by less than a millimetre
  // Deterministic.
  const StillSequence again(o, 0);
  EXPECT_TRUE(identical(again.frame(3).image, seq.frame(3).image));
  // The still hand is the hand of the generator's frame 0 (same model and place).
  const SynthFrame g = SynthGenerator(o).frame(0);
  EXPECT_LT((g.truth.view.keypoints[12].table_mm - f0.truth.view.keypoints[12].table_mm).norm(),
            1.0);
}

TEST(DemoSequence, ScriptedAndDeterministic) {
  const DemoSequence demo({640, 480}, 3);
  EXPECT_EQ(demo.phaseAt(0.5), DemoSequence::Phase::Empty);
  EXPECT_FALSE(demo.frameAt(0.5).truth.hand_present);
  EXPECT_EQ(demo.phaseAt(2.0), DemoSequence::Phase::Entering);
  EXPECT_EQ(demo.phaseAt(7.0), DemoSequence::Phase::Holding);
  EXPECT_EQ(demo.phaseAt(11.5), DemoSequence::Phase::Moving);
  EXPECT_EQ(demo.phaseAt(15.0), DemoSequence::Phase::Holding);
  EXPECT_EQ(demo.phaseAt(20.0), DemoSequence::Phase::Leaving);
  EXPECT_EQ(demo.phaseAt(7.0 + demo.period()), DemoSequence::Phase::Holding);  // loops
  // Entering: partly outside; holding: fully inside and still.
  const SynthFrame entering = demo.frameAt(2.3);
  EXPECT_TRUE(entering.truth.hand_present);
  EXPECT_FALSE(entering.truth.view.fully_inside);
  const SynthFrame a = demo.frameAt(6.0), b = demo.frameAt(9.0);
  EXPECT_TRUE(a.truth.view.fully_inside);
  const int tip = keypointIndex(Finger::Middle, JointKind::Tip);
  EXPECT_LT((a.truth.view.keypoints[tip].table_mm - b.truth.view.keypoints[tip].table_mm).norm(),
            1.0);
  // The move goes beyond any stability tolerance.
  const SynthFrame c = demo.frameAt(15.0);
  EXPECT_GT((a.truth.view.keypoints[tip].table_mm - c.truth.view.keypoints[tip].table_mm).norm(),
            10.0);
  // Same time, same frame; the background is the stored empty table.
  EXPECT_TRUE(identical(demo.frameAt(6.0).image, a.image));
  EXPECT_TRUE(identical(a.background, demo.background()));
  EXPECT_EQ(a.image.size(), cv::Size(640, 480));
}

TEST(DemoSequence, CheapEnoughForTheGui) {
  const DemoSequence demo({640, 480}, 4);
  demo.frameAt(6.0);
  const auto t0 = std::chrono::steady_clock::now();
  const int n = 10;
  for (int i = 0; i < n; ++i) demo.frameAt(5.0 + i / 15.0);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / n;
  RecordProperty("demo_ms_per_640x480_frame", std::to_string(ms));
  std::cout << "[ info ] demo frame 640x480: " << ms << " ms\n";
  EXPECT_LT(ms, 200.0);  // generous for shared machines; ~20-40 ms on an idle core
}

}  // namespace
}  // namespace fj::core
