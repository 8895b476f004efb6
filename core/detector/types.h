// Vocabulary shared by every stage of the detector and by every consumer of its result.
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace fj::core {

enum class Finger { Thumb = 0, Index = 1, Middle = 2, Ring = 3, Little = 4 };
inline constexpr int kFingerCount = 5;
inline constexpr std::array<Finger, kFingerCount> kAllFingers = {
    Finger::Thumb, Finger::Index, Finger::Middle, Finger::Ring, Finger::Little};

// The four inter-finger gaps, in the order of the JSON schema.
enum class Gap { ThumbIndex = 0, IndexMiddle = 1, MiddleRing = 2, RingLittle = 3 };
inline constexpr int kGapCount = 4;

// Joints of one finger. For the thumb, Pip is its interphalangeal (IP) joint and Dip is unused.
enum class JointKind { Tip = 0, Dip = 1, Pip = 2, Mcp = 3 };

enum class Handedness { Unknown, Left, Right };

enum class Status {
  Detected,  // all stages succeeded and verification accepted (or was switched off)
  Rejected,  // something was found but a stage failed or verification refused it: see reasons
  NoHand,    // no foreground object large enough to be a hand
  Error      // the input could not be processed (bad image, wrong background size, ...)
};

// Machine-readable reasons. The UI translates them; the CLI writes their snake_case names.
enum class Reason {
  NoForeground,              // nothing differs from the table
  HandTooSmall,              // the largest object is smaller than the minimum hand area
  HandTouchesBorder,         // the hand (not the forearm) leaves the image: partly outside the view
  WristNotFound,             // no forearm side could be decided
  TooFewFingertips,          // fewer than five fingertips: fingers closed, bent or outside
  ThumbNotFound,             // five tips but no plausible thumb among the end tips
  GapNotFound,               // a gap between two neighbouring tips could not be located
  JointOutsideHand,          // a joint lies outside the segmented hand area
  JointDistanceImplausible,  // a joint is implausibly near to or far from the hand centre
  FingersCross,              // two finger vectors intersect
  McpsOverlap,               // two MCP joints are closer than a fraction of the finger width
  FingerLengthImplausible,   // finger length proportions outside the anatomical range
  FingerWidthImplausible,    // widths of the fingers disagree or are implausible for the hand
  FingerSpreadImplausible,   // finger directions (the thumb's too) fan out wider than a hand can
  WrongHand,                 // the caller expected the other hand
  BackgroundSizeMismatch,    // the background frame has another size than the image
  ImageUnreadable,           // the file is missing, empty, truncated or not an image
  ImageUnsupported           // the pixel format or size cannot be processed
};

std::string_view toString(Finger f);
std::string_view toString(Gap g);
std::string_view toString(Status s);
std::string_view toString(Handedness h);
std::string_view toString(Reason r);
std::optional<Reason> reasonFromString(std::string_view s);
std::optional<Finger> fingerFromString(std::string_view s);

// Index into arrays of five fingers / four gaps.
constexpr int idx(Finger f) {
  return static_cast<int>(f);
}
constexpr int idx(Gap g) {
  return static_cast<int>(g);
}

}  // namespace fj::core
