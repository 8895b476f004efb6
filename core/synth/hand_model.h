// The parametric 3D hand of the synthetic generator: a hand lying palm-down on the table, built
// from tapered capsules (phalanges, thumb metacarpal), a domed rounded palm polygon, skin webs
// between the fingers and a forearm (optionally in a sleeve).
//
// Hand-local frame ("local"): mm, z up with the table plane at z = 0, origin at the centre of the
// wrist crease on the table, +y distal along the middle metacarpal. For a right hand the thumb
// lies on the -x side (palm-down, seen from above); a left hand is the mirror image (x -> -x). A
// HandPose places the local frame on the table (rotation about z, then translation).
//
// Anatomy: the phalanx lengths start from Buryanov A., Kotiuk V., "Proportions of hand segments",
// Int. J. Morphol. 28(3):755-758, 2010 (distal : middle : proximal, mm: index 15.8:22.4:39.8,
// middle 17.4:26.3:44.6, ring 17.3:25.7:41.4, little 16.0:18.1:32.7), scaled with the hand length
// (wrist crease to middle fingertip, 165-205 mm). Those are bone lengths; the joints are seen, and
// labelled, on the back of the hand, and there the person-made labels of 46 real hands
// (../shared/data/11k_dorsal) put the MCP 0.15-0.2 finger widths nearer the PIP than the bones do
// and the thumb, which lies on its side, foreshortened, 0.7 finger widths shorter from tip to MCP
// than its bones (proximal 31, distal 24 mm). So each finger keeps Buryanov's distal : middle
// split, while its tip->PIP and PIP->MCP lengths, and the thumb's tip->IP and IP->MCP, take the
// labels' medians in finger widths (test
// SynthGenerator.JointsHaveTheProportionsOfTheLabelledHands). The thumb's metacarpal (45 mm at the
// reference size), the metacarpal-head positions, widths and heights are approximate values chosen
// to look like adult hands. The fingertip pad adds 2.5 mm beyond the distal phalanx.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string_view>
#include <vector>

#include "detector/types.h"
#include "io/coco.h"
#include "synth/rng.h"

namespace fj::core {

// The 21-point hand layout (kHandKeypointCount, keypointName, keypointIndex) is io/coco.h's.
// The finger a keypoint belongs to (-1 for the wrist).
int keypointFinger(int keypoint);

// Part ids of the rendered part buffer (0 = table).
namespace part {
inline constexpr std::uint8_t kNone = 0, kPalm = 1, kWeb = 2, kForearm = 3, kSleeve = 4;
// Phalanges: 16 + 4 * finger + segment (thumb: 0 metacarpal, 1 proximal, 2 distal; other fingers:
// 0 proximal, 1 middle, 2 distal).
constexpr std::uint8_t finger(int f, int segment) {
  return static_cast<std::uint8_t>(16 + 4 * f + segment);
}
constexpr int fingerOf(std::uint8_t p) {
  return p >= 16 ? (p - 16) / 4 : -1;
}
constexpr int segmentOf(std::uint8_t p) {
  return p >= 16 ? (p - 16) % 4 : -1;
}
// Parts of the hand proper (not forearm or sleeve).
constexpr bool isHand(std::uint8_t p) {
  return p == kPalm || p == kWeb || p >= 16;
}
}  // namespace part

enum class HandSide { Left, Right };
std::string_view toString(HandSide side);

// A tapered capsule (round cone): axis a -> b (local mm), radii ra at a and rb at b.
struct SynthCapsule {
  Eigen::Vector3d a, b;
  double ra = 0.0, rb = 0.0;
  std::uint8_t part = part::kNone;
  double blend_mm = 2.0;  // smooth-union radius with what is already there
};

// The palm: a convex polygon (counter-clockwise seen from above, local mm) with a domed top and
// rounded edges.
struct SynthPalm {
  std::vector<Eigen::Vector2d> polygon;
  double height_wrist = 26.0;     // top height at the wrist crease, mm
  double height_knuckles = 22.0;  // top height at the metacarpal heads, mm
  double knuckle_y = 85.0;        // local y of the metacarpal heads, mm
  double dome = 0.18;             // relative drop of the height towards the sides
  double half_width = 40.0;       // mm, for the dome
  double centre_x = 0.0;          // mm, x of the dome's ridge
  double edge_radius = 13.0;      // mm, rounding of the edges
  double blend_mm = 6.0;
};

// A digit's centre line for the webs: axis points (local mm; z = axis height) and radii there.
struct SynthLimb {
  std::vector<Eigen::Vector3d> axis;
  std::vector<double> radii;
};

// The skin between two neighbouring digits: the region between the two digits' centre lines on
// the proximal side of its free edge, a smooth curve from digit a's side through the apex (the
// bottom of the U) to digit b's side. Its height rises from h_edge at the free edge (rounded with
// edge_radius) to h_base `ramp` mm behind it, and stays just below the digits' surfaces.
struct SynthWeb {
  Eigen::Vector2d apex = Eigen::Vector2d::Zero();  // bottom of the U on the table, local mm
  Eigen::Vector2d e_s = Eigen::Vector2d::UnitY();  // distal direction (bisector of the digits)
  std::vector<Eigen::Vector2d> edge;               // free edge polyline, local mm
  SynthLimb limb_a, limb_b;
  double reach = 40.0;       // mm, largest distance behind the free edge
  double h_edge = 7.0;       // mm
  double h_base = 16.0;      // mm
  double ramp = 20.0;        // mm
  double edge_radius = 3.0;  // mm
  double blend_mm = 3.0;
};

struct SynthForearm {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  // wrist centre, local mm
  Eigen::Vector2d dir = -Eigen::Vector2d::UnitY();   // unit, proximal
  double length = 500.0;                             // mm
  double cap = 22.0;            // mm, ellipsoidal end reaching distally into the palm
  double a0 = 29.0, a1 = 37.0;  // half widths at the wrist and 150 mm proximal, mm
  double b0 = 17.0, b1 = 23.0;  // half heights (axis height), mm
  bool sleeve = false;
  double sleeve_start = 60.0;     // mm proximal of the wrist
  double sleeve_thickness = 5.0;  // mm added to the radius
  double fold_amplitude = 1.5;    // mm
  double fold_wavelength = 22.0;  // mm
  double fold_phase = 0.0;        // rad
  double cuff_wave = 3.0;         // mm, waviness of the cuff edge
  cv::Vec3f sleeve_bgr{90, 60, 40};
  double blend_mm = 11.0;
};

// A smooth additive bump on the back of the hand (the knuckle over a metacarpal head):
// amplitude * exp(-(a / sigma_along)^2 - (c / sigma_across)^2) in the frame of `dir`, faded out
// where the surface is low (the sides of the hand).
struct SynthBump {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d dir = Eigen::Vector2d::UnitY();
  double amplitude = 2.0, sigma_along = 7.0, sigma_across = 6.0;  // mm
};

// One digit: joint centres on its axis (local mm) and radii there. Index..little: MCP, PIP, DIP,
// distal end of the axis; thumb: CMC, MCP, IP, distal end of the axis. `tip` is the fingertip
// keypoint (end of the axis plus its radius along the axis, at axis height).
struct SynthFinger {
  std::array<Eigen::Vector3d, 4> joints;
  std::array<double, 4> radii{};
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();
  double distal_length = 0.0;                           // mm, distal phalanx including the pad
  Eigen::Vector2d nail_side = Eigen::Vector2d::Zero();  // unit, the side the nail is rolled to
  double nail_roll = 0.0;  // rad, roll of the nail centre away from straight up
};

struct HandAppearance {
  double skin_tone = 0.3;             // 0 pale .. 1 dark brown
  cv::Vec3f skin_bgr{160, 180, 220};  // albedo under the nominal light, grey levels
  bool nail_polish = false;
  cv::Vec3f polish_bgr{40, 30, 180};
  double crease_strength = 0.15;  // relative darkening of the knuckle creases
  std::uint64_t texture_seed = 0;
};

struct HandOptions {
  double min_hand_length_mm = 165.0, max_hand_length_mm = 205.0;
  double touching_probability = 0.15;  // per pair of neighbouring long fingers
  double max_spread_deg = 20.0;        // between neighbouring long fingers
  double sleeve_probability = 0.5;
  double nail_polish_probability = 0.12;
  double left_probability = 0.5;
  double flexion_mm = 2.5;  // largest lift of a PIP joint off its flat position
};

struct HandModel {
  HandSide side = HandSide::Right;
  double hand_length_mm = 0.0;   // wrist crease to middle fingertip (straight)
  double finger_width_mm = 0.0;  // middle finger across its PIP (2 * radius)
  double thumb_abduction_deg = 0.0;
  std::array<double, 3> spread_deg{};      // index-middle, middle-ring, ring-little (signed)
  std::array<bool, kGapCount> touching{};  // gap pairs whose fingers touch (thumb_index: never)

  std::array<SynthFinger, kFingerCount> fingers;
  std::vector<SynthCapsule> capsules;  // thumb metacarpal, phalanges
  std::vector<SynthBump> knuckles;     // over the metacarpal heads of the long fingers
  SynthPalm palm;
  std::array<SynthWeb, kGapCount> webs;
  SynthForearm forearm;
  HandAppearance look;

  std::array<Eigen::Vector3d, kHandKeypointCount> keypoints;  // local mm
  // Local-frame bounding box of the hand without the forearm (table footprint), mm.
  Eigen::Vector2d bounds_min, bounds_max;
  // Largest height of any part, mm.
  double max_height_mm = 0.0;
};

// Samples a random hand. Consumes numbers from `rng` only.
HandModel sampleHand(Rng& rng, const HandOptions& options);

// Placement of the local frame on the table: p_table = Rz(angle) * p_local + (x, y, 0).
struct HandPose {
  double x_mm = 0.0, y_mm = 0.0;
  double angle_rad = 0.0;
  Eigen::Vector3d toTable(const Eigen::Vector3d& p) const;
  Eigen::Vector3d toLocal(const Eigen::Vector3d& p) const;
  Eigen::Vector3d dirToLocal(const Eigen::Vector3d& d) const;
};

}  // namespace fj::core
