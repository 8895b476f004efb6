#include "stability/stability_monitor.h"

#include <algorithm>
#include <cmath>

#include "detector/errors.h"

namespace fj::core {

std::string_view toString(GuidanceState s) {
  switch (s) {
    case GuidanceState::NoHand:
      return "no_hand";
    case GuidanceState::PartlyOutside:
      return "partly_outside";
    case GuidanceState::WrongHand:
      return "wrong_hand";
    case GuidanceState::NotAccepted:
      return "not_accepted";
    case GuidanceState::Moving:
      return "moving";
    case GuidanceState::HoldingStill:
      return "holding_still";
    case GuidanceState::Stable:
      return "stable";
  }
  return "no_hand";
}

std::string_view toString(JointStability s) {
  switch (s) {
    case JointStability::Unmeasured:
      return "unmeasured";
    case JointStability::Settling:
      return "settling";
    case JointStability::Stable:
      return "stable";
  }
  return "unmeasured";
}

void StabilityOptions::check() const {
  auto bad = [](const char* field, const char* why) {
    throw Error(ErrorCode::InvalidOptions, field, why);
  };
  if (!(tolerance_px > 0.0 && tolerance_px < 1000.0))
    bad("stability.tolerance_px", "must be in (0, 1000) px");
  if (!(tolerance_mm > 0.0 && tolerance_mm < 1000.0))
    bad("stability.tolerance_mm", "must be in (0, 1000) mm");
  if (!(hold_time_s >= 0.0 && hold_time_s <= 60.0))
    bad("stability.hold_time_s", "must be in [0, 60] s");
  if (min_frames < 1 || min_frames > 1000) bad("stability.min_frames", "must be in [1, 1000]");
  if (working_area.width < 0 || working_area.height < 0)
    bad("stability.working_area", "must not have a negative size");
}

JointSet jointSetOf(const DetectionResult& r) {
  JointSet js;
  if (!r.hasJoints()) return js;
  for (const auto& f : r.fingers)
    for (const Keypoint* k : {&f.tip, &f.dip, &f.pip, &f.mcp})
      if (k->valid) js.points.emplace_back(k->pos.x, k->pos.y, 0.f);
  return js;
}

StabilityMonitor::StabilityMonitor(const StabilityOptions& options) {
  setOptions(options);
}

void StabilityMonitor::setOptions(const StabilityOptions& options) {
  options.check();
  options_ = options;
  reset();
}

void StabilityMonitor::reset() {
  state_ = GuidanceState::NoHand;
  reference_ = {};
  sum_.clear();
  counts_.clear();
  frames_ = 0;
  start_s_ = 0.0;
}

StabilityUpdate StabilityMonitor::interrupt(GuidanceState state, std::vector<Reason> reasons) {
  StabilityUpdate u;
  u.lost_stable = state_ == GuidanceState::Stable;
  u.state = state;
  u.reasons = std::move(reasons);
  reference_ = {};
  sum_.clear();
  counts_.clear();
  frames_ = 0;
  state_ = state;
  return u;
}

StabilityUpdate StabilityMonitor::update(const DetectionResult& r, double t_s,
                                         const JointSet* joints_3d) {
  const bool hand = r.status == Status::Detected || r.status == Status::Rejected;
  const bool entered = hand && !had_hand_;
  had_hand_ = hand;
  auto finish = [&](StabilityUpdate u) {
    u.entered = entered;
    return u;
  };
  if (!hand) return finish(interrupt(GuidanceState::NoHand, {}));

  // The wrong hand matters more to the patient than where it lies.
  if (options_.expected_hand && r.hand != Handedness::Unknown && r.hand != *options_.expected_hand)
    return finish(interrupt(GuidanceState::WrongHand, {Reason::WrongHand}));
  // Partly outside: the hand leaves the image, or a joint lies outside the working area.
  bool outside = r.hand_touches_border;
  if (!outside && !options_.working_area.empty() && r.hasJoints()) {
    for (const auto& f : r.fingers)
      for (const Keypoint* k : {&f.tip, &f.pip, &f.mcp})
        if (k->valid && !options_.working_area.contains(k->pos)) outside = true;
  }
  if (outside) return finish(interrupt(GuidanceState::PartlyOutside, {Reason::HandTouchesBorder}));
  if (r.status != Status::Detected) return finish(interrupt(GuidanceState::NotAccepted, r.reasons));

  JointSet current = joints_3d ? *joints_3d : jointSetOf(r);
  if (current.points.empty()) return finish(interrupt(GuidanceState::Moving, {}));
  const double tolerance = current.three_d ? options_.tolerance_mm : options_.tolerance_px;

  const auto measured = [](const cv::Point3f& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  std::size_t in_current = 0;
  for (const auto& p : current.points) in_current += measured(p) ? 1 : 0;
  if (in_current == 0) return finish(interrupt(GuidanceState::Moving, {}));

  StabilityUpdate u;
  u.motion = std::numeric_limits<double>::infinity();
  if (reference_.points.size() == current.points.size() && reference_.three_d == current.three_d) {
    std::size_t common = 0;
    double motion = 0.0;
    for (std::size_t i = 0; i < current.points.size(); ++i) {
      if (!measured(current.points[i]) || !measured(reference_.points[i])) continue;
      ++common;
      motion =
          std::max(motion, static_cast<double>(cv::norm(current.points[i] - reference_.points[i])));
    }
    if (common > 0 && 2 * common >= in_current) u.motion = motion;
  }
  auto accumulate = [&] {
    for (std::size_t i = 0; i < current.points.size(); ++i)
      if (measured(current.points[i])) {
        sum_[i] += current.points[i];
        ++counts_[i];
      }
  };
  if (u.motion > tolerance) {
    // Moved (or the first still frame): this frame starts a new hold.
    const bool was_holding = frames_ > 0;
    u.lost_stable = state_ == GuidanceState::Stable;
    reference_ = current;
    sum_.assign(current.points.size(), cv::Point3f(0.f, 0.f, 0.f));
    counts_.assign(current.points.size(), 0);
    accumulate();
    frames_ = 1;
    start_s_ = t_s;
    state_ = was_holding || u.lost_stable ? GuidanceState::Moving : GuidanceState::HoldingStill;
    if (!std::isfinite(u.motion)) u.motion = 0.0;
  } else {
    accumulate();
    // A joint first measured during the hold is compared from now on against where it appeared.
    for (std::size_t i = 0; i < current.points.size(); ++i)
      if (measured(current.points[i]) && !measured(reference_.points[i]))
        reference_.points[i] = current.points[i];
    ++frames_;
    state_ = state_ == GuidanceState::Stable ? GuidanceState::Stable : GuidanceState::HoldingStill;
  }
  u.still_frames = frames_;
  u.held_s = t_s - start_s_;
  u.progress =
      options_.hold_time_s > 0 ? std::clamp(u.held_s / options_.hold_time_s, 0.0, 1.0) : 1.0;
  if (state_ != GuidanceState::Stable && state_ != GuidanceState::Moving &&
      u.held_s >= options_.hold_time_s && frames_ >= options_.min_frames) {
    state_ = GuidanceState::Stable;
    u.became_stable = true;
    u.stable_joints.three_d = current.three_d;
    for (std::size_t i = 0; i < sum_.size(); ++i)
      u.stable_joints.points.push_back(counts_[i] > 0
                                           ? sum_[i] * (1.f / static_cast<float>(counts_[i]))
                                           : cv::Point3f(std::numeric_limits<float>::quiet_NaN(),
                                                         std::numeric_limits<float>::quiet_NaN(),
                                                         std::numeric_limits<float>::quiet_NaN()));
  }
  u.state = state_;
  u.joints.reserve(current.points.size());
  for (std::size_t i = 0; i < current.points.size(); ++i)
    u.joints.push_back(!measured(current.points[i]) ? JointStability::Unmeasured
                       : state_ == GuidanceState::Stable && counts_[i] >= options_.min_frames
                           ? JointStability::Stable
                           : JointStability::Settling);
  return finish(u);
}

}  // namespace fj::core
