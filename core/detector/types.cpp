#include "detector/types.h"

#include <utility>

namespace fj::core {
namespace {

constexpr std::array<std::pair<Reason, std::string_view>, 18> kReasonNames = {{
    {Reason::NoForeground, "no_foreground"},
    {Reason::HandTooSmall, "hand_too_small"},
    {Reason::HandTouchesBorder, "hand_touches_border"},
    {Reason::WristNotFound, "wrist_not_found"},
    {Reason::TooFewFingertips, "too_few_fingertips"},
    {Reason::ThumbNotFound, "thumb_not_found"},
    {Reason::GapNotFound, "gap_not_found"},
    {Reason::JointOutsideHand, "joint_outside_hand"},
    {Reason::JointDistanceImplausible, "joint_distance_implausible"},
    {Reason::FingersCross, "fingers_cross"},
    {Reason::McpsOverlap, "mcps_overlap"},
    {Reason::FingerLengthImplausible, "finger_length_implausible"},
    {Reason::FingerWidthImplausible, "finger_width_implausible"},
    {Reason::FingerSpreadImplausible, "finger_spread_implausible"},
    {Reason::WrongHand, "wrong_hand"},
    {Reason::BackgroundSizeMismatch, "background_size_mismatch"},
    {Reason::ImageUnreadable, "image_unreadable"},
    {Reason::ImageUnsupported, "image_unsupported"},
}};

constexpr std::array<std::string_view, kFingerCount> kFingerNames = {"thumb", "index", "middle",
                                                                     "ring", "little"};

}  // namespace

std::string_view toString(Finger f) {
  return kFingerNames[idx(f)];
}

std::string_view toString(Gap g) {
  constexpr std::array<std::string_view, kGapCount> names = {"thumb_index", "index_middle",
                                                             "middle_ring", "ring_little"};
  return names[idx(g)];
}

std::string_view toString(Status s) {
  switch (s) {
    case Status::Detected:
      return "detected";
    case Status::Rejected:
      return "rejected";
    case Status::NoHand:
      return "no_hand";
    case Status::Error:
      return "error";
  }
  return "error";
}

std::string_view toString(Handedness h) {
  switch (h) {
    case Handedness::Left:
      return "left";
    case Handedness::Right:
      return "right";
    case Handedness::Unknown:
      return "unknown";
  }
  return "unknown";
}

std::string_view toString(Reason r) {
  for (const auto& [reason, name] : kReasonNames)
    if (reason == r) return name;
  return "unknown";
}

std::optional<Reason> reasonFromString(std::string_view s) {
  for (const auto& [reason, name] : kReasonNames)
    if (name == s) return reason;
  return std::nullopt;
}

std::optional<Finger> fingerFromString(std::string_view s) {
  for (int i = 0; i < kFingerCount; ++i)
    if (kFingerNames[i] == s) return static_cast<Finger>(i);
  return std::nullopt;
}

}  // namespace fj::core
