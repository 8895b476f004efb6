#include "eval/evaluation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "constructed.h"

namespace fj::core {
namespace {

TEST(ScoreImage, LabelledPointsAndTheirErrors) {
  const ImageLabels lab = truthLabels("a.png");
  const ImageEval im = scored("a.png", detection({3, 4}), &lab);
  // 5 tips + 5 PIPs + 5 MCPs (visibility 1 included) + the one gap with visibility 2.
  ASSERT_EQ(im.points.size(), 16u);
  EXPECT_EQ(im.fw_source, "labels");
  EXPECT_DOUBLE_EQ(im.fw_px, 20.0);
  for (const ScoredPoint& p : im.points) {
    ASSERT_TRUE(p.detected);
    EXPECT_NEAR(p.error.d_px, 5.0, 1e-5);
    EXPECT_NEAR(p.error.w_px, 4.0, 1e-5);   // along (0, 1): towards the tip
    EXPECT_NEAR(p.error.h_px, -3.0, 1e-5);  // n = (-1, 0)
    EXPECT_NEAR(p.error.d_fw, 0.25, 1e-6);
  }
  EXPECT_NEAR(im.max_d_fw, 0.25, 1e-6);
  EXPECT_FALSE(im.bad);
  EXPECT_EQ(im.points.back().slot, *pointSlotIndex("gap_thumb_index"));
}

TEST(ScoreImage, DetectorWidthWhenNotLabelled) {
  ImageLabels lab = truthLabels("a.png");
  lab.finger_width_px.reset();
  EXPECT_FALSE(scored("a.png", detection({0, 9}), &lab).bad);  // 9 px = 0.5 * 18 px: not beyond
  const ImageEval im = scored("a.png", detection({0, 10}), &lab);
  EXPECT_EQ(im.fw_source, "detector");
  EXPECT_DOUBLE_EQ(im.fw_px, 18.0);
  EXPECT_TRUE(im.bad);
}

TEST(ScoreImage, OnlyAMisplacedJointMakesAFrameBad) {
  // The robot scans the joints: a tip or a web 1.5 FW off leaves the frame good (its error is still
  // scored), an MCP, a PIP or the thumb's IP 0.75 FW off makes it bad.
  const ImageLabels lab = truthLabels("a.png");
  DetectionResult r = detection();
  r.fingers[2].tip.pos += cv::Point2f(0, 30);
  r.gaps[0].pos += cv::Point2f(30, 0);
  const ImageEval tip_and_web = scored("a.png", r, &lab);
  EXPECT_NEAR(tip_and_web.max_d_fw, 1.5, 1e-5);
  EXPECT_FALSE(tip_and_web.bad);
  for (const JointKind k : {JointKind::Mcp, JointKind::Pip}) {
    for (const int f : {0, 3}) {
      DetectionResult j = detection();
      (k == JointKind::Mcp ? j.fingers[f].mcp : j.fingers[f].pip).pos += cv::Point2f(0, 15);
      EXPECT_TRUE(scored("a.png", j, &lab).bad) << "finger " << f;
    }
  }
}

TEST(ScoreImage, NoJointsNothingDetected) {
  const ImageLabels lab = truthLabels("a.png");
  DetectionResult r;
  r.status = Status::Rejected;
  r.reasons = {Reason::TooFewFingertips};
  const ImageEval im = scored("a.png", r, &lab);
  EXPECT_FALSE(im.has_joints);
  EXPECT_EQ(im.points.size(), 16u);
  for (const ScoredPoint& p : im.points) EXPECT_FALSE(p.detected);
  EXPECT_TRUE(std::isnan(im.max_d_fw));
}

TEST(IsAccepted, NeedsDetectedJointsAndNoReasons) {
  DetectionResult r = detection();
  EXPECT_TRUE(isAccepted(r));
  r.reasons = {Reason::FingerLengthImplausible};  // status says detected, reasons say otherwise
  EXPECT_FALSE(isAccepted(r));
  r = detection();
  r.status = Status::Rejected;
  EXPECT_FALSE(isAccepted(r));
  r = detection();
  r.fingers[2].pip.valid = false;
  EXPECT_FALSE(isAccepted(r));
}

class SummaryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f : {"good.png", "bad.png", "rej_bad.png", "rej_good.png", "nohand.png",
                          "missing.png", "odd.png"})
      labels.push_back(truthLabels(f));
    // Accepted and good (left hand, subject 1), accepted and bad (right, subject 2).
    images.push_back(scored("good.png", detection({1, 0}), &labels[0]));
    images.back().hand = "left";
    images.back().subject_id = "1";
    images.back().flags["motion_blur"] = false;
    DetectionResult bad = detection();
    bad.fingers[3].mcp.pos += cv::Point2f(0, 15);  // 0.75 FW
    images.push_back(scored("bad.png", bad, &labels[1]));
    images.back().hand = "right";
    images.back().subject_id = "2";
    images.back().flags["motion_blur"] = true;
    images.back().moving = true;
    images.back().result.timing.total_ms = 20.0;
    // Refused by verification: one really bad, one good.
    DetectionResult rb = detection();
    rb.fingers[0].pip.pos += cv::Point2f(0, -30);  // the thumb's IP, 1.5 FW off
    rb.status = Status::Rejected;
    rb.reasons = {Reason::FingerLengthImplausible};
    images.push_back(scored("rej_bad.png", rb, &labels[2]));
    DetectionResult rg = detection();
    rg.status = Status::Rejected;
    rg.reasons = {Reason::FingersCross, Reason::FingerLengthImplausible};
    images.push_back(scored("rej_good.png", rg, &labels[3]));
    // Failed before the joints.
    DetectionResult nh;
    nh.status = Status::Rejected;
    nh.reasons = {Reason::TooFewFingertips};
    images.push_back(scored("nohand.png", nh, &labels[4]));
    // Missing file.
    ImageEval missing = scored("missing.png", DetectionResult{}, &labels[5]);
    missing.missing = true;
    missing.error = "missing.png: no such file";
    images.push_back(missing);
    // Status detected with reasons: counted as rejected (good geometry).
    DetectionResult odd = detection();
    odd.reasons = {Reason::FingerWidthImplausible};
    images.push_back(scored("odd.png", odd, &labels[6]));
  }
  std::vector<ImageLabels> labels;
  std::vector<ImageEval> images;
};

TEST_F(SummaryTest, CountsAndDetectionRate) {
  const EvalSummary s = summarise(images, {});
  EXPECT_EQ(s.images_listed, 7);
  EXPECT_EQ(s.labelled_images, 7);
  EXPECT_EQ(s.evaluated, 6);
  EXPECT_EQ(s.missing, 1);
  EXPECT_EQ(s.accepted, 2);
  EXPECT_EQ(s.rejected, 4);
  // Labelled in the 6 evaluated images, detected in the 2 accepted ones.
  EXPECT_EQ(s.overall.labelled, 6 * 16);
  EXPECT_EQ(s.overall.detected, 2 * 16);
  EXPECT_DOUBLE_EQ(s.overall.detection_rate, 2.0 / 6);
  // 31 of the 32 detected points are within 0.5 FW (the bad ring MCP is not).
  EXPECT_DOUBLE_EQ(s.overall.d.within_0_5fw, 31.0 / 32);
  ASSERT_EQ(s.per_point.size(), 16u);
  EXPECT_EQ(s.per_point.front().name, "thumb_mcp");
  const auto ring = std::find_if(s.per_point.begin(), s.per_point.end(),
                                 [](const PointSummary& p) { return p.name == "ring_mcp"; });
  ASSERT_NE(ring, s.per_point.end());
  EXPECT_EQ(ring->detected, 2);
  EXPECT_DOUBLE_EQ(ring->d.within_0_5fw, 0.5);
  EXPECT_NEAR(ring->d.median_abs_px, 8.0, 1e-5);  // median of 1 and 15
  ASSERT_EQ(s.per_kind.size(), 4u);               // mcp, pip, tip, gap (no DIPs labelled)
  EXPECT_EQ(s.per_kind[3].name, "gap");
  EXPECT_EQ(s.per_kind[3].labelled, 6);
}

TEST_F(SummaryTest, VerificationPrecisionAndRecall) {
  const EvalSummary s = summarise(images, {});
  const VerificationSummary& v = s.verification;
  EXPECT_EQ(v.judged, 5);  // the evaluated images with joints
  EXPECT_EQ(v.rejected, 3);
  EXPECT_EQ(v.rejected_bad, 1);
  EXPECT_EQ(v.rejected_good, 2);
  EXPECT_EQ(v.accepted_bad, 1);
  EXPECT_EQ(v.accepted_good, 1);
  EXPECT_DOUBLE_EQ(v.precision, 1.0 / 3);
  EXPECT_DOUBLE_EQ(v.recall, 0.5);
  EXPECT_EQ(v.rejection_reasons.at("finger_length_implausible"), 2);
  EXPECT_EQ(v.rejection_reasons.at("fingers_cross"), 1);
  EXPECT_EQ(v.rejection_reasons.at("finger_width_implausible"), 1);
  EXPECT_EQ(v.failure_reasons.at("too_few_fingertips"), 1);
  EXPECT_EQ(v.detected_with_reasons, 1);
}

TEST_F(SummaryTest, SplitsBySubjectHandAndFlags) {
  const EvalSummary s = summarise(images, {});
  auto find = [&](const std::string& key, const std::string& value) -> const SplitSummary* {
    for (const auto& g : s.splits)
      if (g.key == key && g.value == value) return &g;
    return nullptr;
  };
  const SplitSummary* left = find("hand", "left");
  ASSERT_TRUE(left);
  EXPECT_EQ(left->images, 1);
  EXPECT_EQ(left->accepted, 1);
  EXPECT_DOUBLE_EQ(left->points.d.within_0_5fw, 1.0);
  const SplitSummary* right = find("hand", "right");
  ASSERT_TRUE(right);
  EXPECT_DOUBLE_EQ(right->points.d.within_0_5fw, 15.0 / 16);
  ASSERT_TRUE(find("subject", "2"));
  const SplitSummary* blur = find("flag:motion_blur", "true");
  ASSERT_TRUE(blur);
  EXPECT_EQ(blur->images, 1);
  EXPECT_FALSE(find("table", "dark"));  // no image knows its table
  EXPECT_FALSE(find("field:annotators", "A"));
  // Splits carry per-kind figures: the bad ring MCP is the right hand's only miss.
  ASSERT_EQ(right->per_kind.size(), 4u);  // mcp, pip, tip, gap
  EXPECT_EQ(right->per_kind[0].name, "mcp");
  EXPECT_DOUBLE_EQ(right->per_kind[0].d.within_0_5fw, 4.0 / 5);
  EXPECT_DOUBLE_EQ(right->per_kind[1].d.within_0_5fw, 1.0);
}

TEST_F(SummaryTest, SplitsByRequestedFields) {
  images[0].fields["annotators"] = "A+B";
  images[1].fields["annotators"] = "C";
  images[2].fields["annotators"] = "C";
  const EvalSummary s = summarise(images, {});
  std::vector<const SplitSummary*> found;
  for (const auto& g : s.splits)
    if (g.key == "field:annotators") found.push_back(&g);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[0]->value, "A+B");
  EXPECT_EQ(found[0]->images, 1);
  EXPECT_EQ(found[1]->value, "C");
  EXPECT_EQ(found[1]->images, 2);
  EXPECT_EQ(found[1]->accepted, 1);  // bad.png; rej_bad.png was refused
  EXPECT_DOUBLE_EQ(found[1]->points.d.within_0_5fw, 15.0 / 16);
  EXPECT_EQ(s.handedness.labelled, 2);
  EXPECT_EQ(s.handedness.correct, 1);  // the left hand was detected as right
}

TEST_F(SummaryTest, TimingOfAcceptedAndMovingFrames) {
  const EvalSummary s = summarise(images, {});
  EXPECT_EQ(s.timing.accepted.frames, 2);
  EXPECT_DOUBLE_EQ(s.timing.accepted.total.mean, 15.0);
  EXPECT_NEAR(s.timing.accepted.total.sd, std::sqrt(50.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.timing.accepted.preprocessing.mean, 6.0);
  EXPECT_EQ(s.timing.moving.frames, 1);
  EXPECT_EQ(s.timing.moving_outcomes.at("accepted"), 1);
  EXPECT_EQ(s.timing.all.frames, 6);
}

TEST_F(SummaryTest, WorstFramesFirst) {
  SummaryOptions o;
  o.worst_count = 1;
  const EvalSummary s = summarise(images, o);
  ASSERT_EQ(s.worst.size(), 1u);
  EXPECT_EQ(images[s.worst[0]].file, "bad.png");
  EXPECT_EQ(summarise(images, {}).worst.size(), 2u);  // only accepted frames are ranked
}

TEST_F(SummaryTest, FingertipBoxes) {
  // Boxes around the true tips of "good.png"; one box misses for "bad.png".
  std::vector<cv::Rect2d> boxes;
  for (Finger f : kAllFingers) boxes.emplace_back(100 + 40 * idx(f) - 10, 190, 20, 20);
  images[0].boxes = boxes;
  images[1].boxes = boxes;
  images[1].boxes[4].x += 100;
  images[3].boxes = boxes;  // refused frame
  for (int i : {0, 1, 3}) scoreImage(images[i], &labels[i]);
  SummaryOptions o;
  o.boxes_source = "boxes.json";
  const EvalSummary s = summarise(images, o);
  ASSERT_TRUE(s.boxes);
  EXPECT_EQ(s.boxes->images, 3);
  EXPECT_EQ(s.boxes->accepted, 2);
  EXPECT_EQ(s.boxes->tips_detected, 10);
  EXPECT_EQ(s.boxes->tips_in_box, 9);
  EXPECT_EQ(s.boxes->frames_all_in_box, 1);
  EXPECT_DOUBLE_EQ(s.boxes->share_of_detected, 0.9);
  EXPECT_EQ(s.boxes->with_joints, 3);
  EXPECT_EQ(s.boxes->tips_in_box_with_joints, 14);
  EXPECT_FALSE(summarise(images, {}).boxes);
}

TEST(SequenceSummary, JitterPerPoint) {
  const ImageLabels lab = truthLabels("f.png");
  std::vector<ImageEval> seq;
  for (float dx : {0.f, 1.f, -1.f, 0.f}) seq.push_back(scored("f.png", detection({dx, 0}), &lab));
  DetectionResult lost;
  lost.status = Status::NoHand;
  seq.insert(seq.begin() + 2, scored("f.png", lost, &lab));
  SummaryOptions o;
  o.sequence = true;
  const EvalSummary s = summarise(seq, o);
  ASSERT_TRUE(s.jitter);
  EXPECT_EQ(s.jitter->frames, 5);
  EXPECT_EQ(s.jitter->accepted_frames, 4);
  EXPECT_DOUBLE_EQ(s.jitter->fw_px, 20.0);
  // Tips, PIPs, MCPs and all four gaps are detected; no DIPs.
  ASSERT_EQ(s.jitter->points.size(), 19u);
  const Jitter& j = s.jitter->points[0].jitter;
  EXPECT_EQ(j.frames, 4);
  EXPECT_NEAR(j.sd_px, std::sqrt(2.0 / 3.0), 1e-6);
  EXPECT_EQ(j.steps, 2);  // 0->1 and -1->0; the lost frame breaks the others
  EXPECT_NEAR(j.max_step_px, 1.0, 1e-6);
  EXPECT_FALSE(summarise(seq, {}).jitter);
}

}  // namespace
}  // namespace fj::core
