#include "eval/evaluation.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace fj::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

cv::Point2d toD(cv::Point2f p) {
  return {p.x, p.y};
}

std::string outcomeName(const ImageEval& im) {
  if (im.missing) return "missing";
  if (!im.error.empty()) return "error";
  if (im.accepted) return "accepted";
  return std::string(
      toString(im.result.status == Status::Detected ? Status::Rejected : im.result.status));
}

void addTimes(StageStats& s, const std::vector<const ImageEval*>& frames) {
  std::vector<double> pre, cen, tg, jo, ve, to;
  for (const ImageEval* im : frames) {
    const StageTimes& t = im->result.timing;
    pre.push_back(t.preprocessing_ms);
    cen.push_back(t.centre_rotation_ms);
    tg.push_back(t.tips_gaps_ms);
    jo.push_back(t.joints_ms);
    ve.push_back(t.verification_ms);
    to.push_back(t.total_ms);
  }
  s.frames = static_cast<int>(frames.size());
  s.preprocessing = meanSd(pre);
  s.centre_rotation = meanSd(cen);
  s.tips_gaps = meanSd(tg);
  s.joints = meanSd(jo);
  s.verification = meanSd(ve);
  s.total = meanSd(to);
}

}  // namespace

bool isAccepted(const DetectionResult& r) {
  return r.status == Status::Detected && r.reasons.empty() && r.hasJoints();
}

std::optional<cv::Point2d> detectedPosition(const DetectionResult& r, int slot) {
  if (slot < 0 || slot >= kPointSlotCount) return std::nullopt;
  const PointSlot& s = pointSlots()[slot];
  const Keypoint& k = s.is_gap ? r.gaps[idx(s.gap)] : r.fingers[idx(s.finger)].joint(s.kind);
  if (!k.valid) return std::nullopt;
  return toD(k.pos);
}

void scoreImage(ImageEval& im, const ImageLabels* labels) {
  im.points.clear();
  im.max_d_fw = kNaN;
  im.bad = false;
  im.fw_px = 0.0;
  im.fw_source.clear();
  const DetectionResult& r = im.result;
  if (labels && labels->finger_width_px && *labels->finger_width_px > 0) {
    im.fw_px = *labels->finger_width_px;
    im.fw_source = "labels";
  } else if (r.finger_width_px > 0) {
    im.fw_px = r.finger_width_px;
    im.fw_source = "detector";
  }
  if (labels) {
    for (int slot = 0; slot < kPointSlotCount; ++slot) {
      const PointSlot& s = pointSlots()[slot];
      LabelledPoint truth;
      if (s.is_gap) {
        truth = labels->gaps[idx(s.gap)];
        if (truth.visibility != 2) continue;
      } else {
        const int k = keypointIndex(s.finger, s.kind);
        if (k < 0) continue;
        truth = labels->keypoints[k];
        if (!truth.labelled()) continue;
      }
      ScoredPoint p;
      p.slot = slot;
      p.truth = truth.pos;
      p.visibility = truth.visibility;
      if (im.has_joints) {
        if (const auto pos = detectedPosition(r, slot)) {
          p.detected = true;
          p.detected_pos = *pos;
          const cv::Point2d dir =
              s.is_gap ? toD(r.axis_main) : toD(r.fingers[idx(s.finger)].direction);
          p.error = pointError(p.detected_pos, p.truth, dir, im.fw_px);
          if (std::isfinite(p.error.d_fw)) {
            if (!(im.max_d_fw >= p.error.d_fw)) im.max_d_fw = p.error.d_fw;
            // A frame is bad for the robot when a joint it would scan is misplaced; the tips and
            // the webs are not scanned.
            if (p.error.d_fw > kBadFrameFw && !s.is_gap && s.kind != JointKind::Tip) im.bad = true;
          }
        }
      }
      im.points.push_back(p);
    }
  }
  im.tips_in_boxes = -1;
  if (im.has_joints && !im.boxes.empty()) {
    std::vector<cv::Point2d> tips;
    for (const FingerResult& f : r.fingers) tips.push_back(toD(f.tip.pos));
    im.tips_in_boxes = matchPointsToBoxes(tips, im.boxes);
  }
}

PointSummary summarisePoints(const std::string& name, const std::vector<const ImageEval*>& images,
                             int slot_filter, std::string_view kind_filter) {
  PointSummary s;
  s.name = name;
  std::vector<double> dpx, dfw, wpx, wfw, hpx, hfw;
  for (const ImageEval* im : images) {
    if (!im->evaluated()) continue;
    for (const ScoredPoint& p : im->points) {
      if (slot_filter >= 0 && p.slot != slot_filter) continue;
      if (!kind_filter.empty() && pointSlots()[p.slot].kind_name != kind_filter) continue;
      ++s.labelled;
      if (!im->accepted || !p.detected) continue;
      ++s.detected;
      dpx.push_back(p.error.d_px);
      dfw.push_back(p.error.d_fw);
      wpx.push_back(p.error.w_px);
      wfw.push_back(p.error.w_fw);
      hpx.push_back(p.error.h_px);
      hfw.push_back(p.error.h_fw);
    }
  }
  if (s.labelled > 0) s.detection_rate = static_cast<double>(s.detected) / s.labelled;
  s.d = errorStats(dpx, dfw);
  s.w = errorStats(wpx, wfw);
  s.h = errorStats(hpx, hfw);
  return s;
}

EvalSummary summarise(const std::vector<ImageEval>& images, const SummaryOptions& options) {
  EvalSummary s;
  s.images_listed = static_cast<int>(images.size());
  std::vector<const ImageEval*> labelled, evaluated;
  for (const ImageEval& im : images) {
    if (im.missing)
      ++s.missing;
    else if (!im.error.empty())
      ++s.errors;
    if (im.in_labels && !im.points.empty()) ++s.labelled_images;
    if (im.in_labels && im.evaluated() && !im.points.empty()) labelled.push_back(&im);
    if (!im.evaluated()) continue;
    evaluated.push_back(&im);
    ++s.evaluated;
    if (im.accepted)
      ++s.accepted;
    else if (im.result.status == Status::NoHand)
      ++s.no_hand;
    else
      ++s.rejected;
  }
  s.overall = summarisePoints("all", labelled);
  for (int slot = 0; slot < kPointSlotCount; ++slot) {
    PointSummary p = summarisePoints(std::string(pointSlots()[slot].name), labelled, slot);
    if (p.labelled > 0) s.per_point.push_back(std::move(p));
  }
  for (std::string_view kind : pointKinds()) {
    PointSummary p = summarisePoints(std::string(kind), labelled, -1, kind);
    if (p.labelled > 0) s.per_kind.push_back(std::move(p));
  }

  // Splits by subject, hand side, table and every boolean flag.
  auto split = [&](const std::string& key, auto value_of) {
    std::map<std::string, std::vector<const ImageEval*>> groups;
    for (const ImageEval* im : labelled)
      if (auto v = value_of(*im)) groups[*v].push_back(im);
    for (auto& [value, members] : groups) {
      SplitSummary g;
      g.key = key;
      g.value = value;
      g.images = static_cast<int>(members.size());
      g.accepted = static_cast<int>(std::count_if(members.begin(), members.end(),
                                                  [](const ImageEval* m) { return m->accepted; }));
      g.points = summarisePoints(key + "=" + value, members);
      for (std::string_view kind : pointKinds()) {
        PointSummary p = summarisePoints(std::string(kind), members, -1, kind);
        if (p.labelled > 0) g.per_kind.push_back(std::move(p));
      }
      s.splits.push_back(std::move(g));
    }
  };
  split("subject", [](const ImageEval& im) { return im.subject_id; });
  split("hand", [](const ImageEval& im) { return im.hand; });
  split("table", [](const ImageEval& im) { return im.table; });
  // Every boolean flag and every requested field of the labels splits too ("flag:" / "field:"),
  // by its value in each image that has it.
  auto splitByMap = [&](const std::string& prefix, auto map_of, auto text_of) {
    std::set<std::string> names;
    for (const ImageEval* im : labelled)
      for (const auto& entry : map_of(*im)) names.insert(entry.first);
    for (const std::string& name : names)
      split(prefix + name, [&](const ImageEval& im) -> std::optional<std::string> {
        const auto& m = map_of(im);
        const auto it = m.find(name);
        if (it == m.end()) return std::nullopt;
        return text_of(it->second);
      });
  };
  splitByMap(
      "flag:", [](const ImageEval& im) -> const auto& { return im.flags; },
      [](bool v) { return std::string(v ? "true" : "false"); });
  splitByMap(
      "field:", [](const ImageEval& im) -> const auto& { return im.fields; },
      [](const std::string& v) { return v; });

  for (const ImageEval* im : labelled) {
    if (!im->accepted || !im->hand) continue;
    ++s.handedness.labelled;
    if (*im->hand == toString(im->result.hand)) ++s.handedness.correct;
  }

  // Verification: of the frames that reached the joints, which were refused and were they bad?
  VerificationSummary& v = s.verification;
  v.enabled = options.verification_enabled;
  for (const ImageEval* im : evaluated) {
    const DetectionResult& r = im->result;
    if (r.status == Status::Detected && !r.reasons.empty()) ++v.detected_with_reasons;
    if (im->accepted) continue;
    if (im->has_joints) {
      ++v.rejected_total;
      for (Reason reason : r.reasons) ++v.rejection_reasons[std::string(toString(reason))];
    } else {
      if (r.reasons.empty()) ++v.failure_reasons[std::string(toString(r.status))];
      for (Reason reason : r.reasons) ++v.failure_reasons[std::string(toString(reason))];
    }
  }
  for (const ImageEval* im : labelled) {
    if (!im->has_joints) continue;
    ++v.judged;
    if (!im->accepted) {
      ++v.rejected;
      if (im->bad)
        ++v.rejected_bad;
      else
        ++v.rejected_good;
    } else {
      if (im->bad)
        ++v.accepted_bad;
      else
        ++v.accepted_good;
    }
  }
  if (v.rejected > 0) v.precision = static_cast<double>(v.rejected_bad) / v.rejected;
  if (v.rejected_bad + v.accepted_bad > 0)
    v.recall = static_cast<double>(v.rejected_bad) / (v.rejected_bad + v.accepted_bad);

  // Timing (the paper's table 1).
  std::vector<const ImageEval*> acc, moving;
  for (const ImageEval* im : evaluated) {
    if (im->accepted) acc.push_back(im);
    if (im->moving) {
      moving.push_back(im);
      ++s.timing.moving_outcomes[outcomeName(*im)];
    }
  }
  addTimes(s.timing.accepted, acc);
  addTimes(s.timing.moving, moving);
  addTimes(s.timing.all, evaluated);

  // Fingertip boxes.
  if (!options.boxes_source.empty()) {
    BoxSummary b;
    b.source = options.boxes_source;
    for (const ImageEval& im : images) {
      if (im.boxes.empty()) continue;
      ++b.images;
      if (!im.evaluated()) continue;
      ++b.evaluated;
      if (im.has_joints) {
        ++b.with_joints;
        b.tips_in_box_with_joints += std::max(0, im.tips_in_boxes);
      }
      if (!im.accepted) continue;
      ++b.accepted;
      b.tips_detected += kFingerCount;
      b.tips_in_box += std::max(0, im.tips_in_boxes);
      if (im.tips_in_boxes == kFingerCount) ++b.frames_all_in_box;
    }
    if (b.tips_detected > 0)
      b.share_of_detected = static_cast<double>(b.tips_in_box) / b.tips_detected;
    if (b.evaluated > 0)
      b.share_of_all = static_cast<double>(b.tips_in_box) / (kFingerCount * b.evaluated);
    s.boxes = b;
  }

  // Jitter over a sequence of one still hand.
  if (options.sequence) {
    JitterSummary j;
    j.frames = static_cast<int>(images.size());
    std::vector<double> fws;
    for (const ImageEval& im : images) {
      if (im.accepted) ++j.accepted_frames;
      if (im.evaluated() && im.fw_px > 0) fws.push_back(im.fw_px);
    }
    j.fw_px = fws.empty() ? 0.0 : percentile(fws, 0.5);
    for (int slot = 0; slot < kPointSlotCount; ++slot) {
      std::vector<std::optional<cv::Point2d>> positions;
      bool any = false;
      for (const ImageEval& im : images) {
        std::optional<cv::Point2d> p;
        if (im.evaluated() && im.accepted) p = detectedPosition(im.result, slot);
        any = any || p.has_value();
        positions.push_back(p);
      }
      if (any) j.points.push_back({slot, jitter(positions)});
    }
    s.jitter = j;
  }

  // Worst accepted labelled frames.
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(images.size()); ++i)
    if (images[i].in_labels && images[i].evaluated() && images[i].accepted &&
        std::isfinite(images[i].max_d_fw))
      order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return images[a].max_d_fw > images[b].max_d_fw; });
  if (static_cast<int>(order.size()) > options.worst_count) order.resize(options.worst_count);
  s.worst = order;
  return s;
}

}  // namespace fj::core
