// Every parameter of the detector, grouped by stage, with defaults, units and valid ranges.
//
// Units: "proc px" are pixels of the processing image (the frame decimated by an integer factor to
// about `processing_width_px` wide); "FW" are finger widths as estimated by the detector; ratios
// and fractions are dimensionless. The same table (parameterTable()) drives the YAML file format,
// check() and the settings dialog, so a parameter is described exactly once.
#pragma once

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fj::core {

struct SegmentationOptions {
  int processing_width_px = 400;  // frames wider than ~1.5x this are decimated by an integer factor
  double ratio_threshold = 1.25;  // paper's t: a channel changed when max(a,b)/min(a,b) > t
  double ratio_offset = 6.0;  // grey levels added to a and b before the ratio (dark-table noise)
  double min_change = 30.0;   // summed |a-b| of the changed channels that makes a pixel hand
  double noise_factor = 6.0;  // min_change is raised to this many noise sigmas of the frame
  double chroma_threshold = 0.03;    // change of chromaticity (r,g,b)/sum that also marks a pixel
                                     // as hand: catches nails and pale skin on a white table that
                                     // differ in colour but hardly in intensity (shadows do not;
                                     // the palest skin is about 0.045 from a neutral grey table)
  double chroma_noise_factor = 3.0;  // ... and by this many noise sigmas of the chromaticity
  double shadow_chroma_threshold = 0.025;  // a pixel darker than the stored empty table in
                                           // every channel but of its chromaticity within this
                                           // (or within noise) is a cast shadow, not hand (0:
                                           // off; unused against an estimated table)
  double shadow_min_brightness = 0.3;      // ... if it keeps at least this share of the table's
                                           // brightness (darker is no shadow)
  double core_ratio_threshold =
      1.6;                        // a channel ratio beyond this marks certain hand: the seed of the
                                  // boundary refinement (shadows and pale nails stay below it)
  bool refine_boundary = true;    // place the boundary on the strongest edge between the certain
                                  // hand and the certain table (watershed): removes soft cast
                                  // shadows and keeps pale nails on a light table
  int fill_median_ksize = 5;      // median filter filling dark gaps near the hand (odd, proc px)
  double fill_dark_level = 70.0;  // grey level below which a pixel near the hand counts as dark
  double min_hand_area_fraction = 0.02;  // smallest hand area, fraction of the image area
  double border_fraction = 0.04;         // width of the border band used to estimate the table
};

struct HandFrameOptions {
  double wrist_width_ratio = 0.85;  // a narrowing below this fraction of the palm width is a wrist
  double border_contact_fraction = 0.15;  // contact with the image edge longer than this fraction
                                          // of the palm width marks the forearm side
  bool palm_faces_camera =
      false;  // palm up instead of the platform's dorsal view: flips handedness
};

struct TipsGapsOptions {
  double contour_smoothing_px = 1.5;  // Gaussian sigma along the contour, proc px
  double min_tip_prominence = 0.02;   // palm radii a cap's apex must rise above the chord of its
                                      // arc (about a pixel: a flat bend of the outline is no cap)
  double min_tip_turn_deg = 80.0;     // the outline must turn by this much around a fingertip cap
  double min_tip_distance = 1.05;   // fraction of the palm radius a tip lies beyond the palm centre
  double touching_gap_depth = 0.9;  // gaps shallower than this many FW (from the tip chord) are
                                    // treated as touching fingers and extended along the valley
  double valley_max_length = 2.5;   // how far a gap may be extended, FW
};

// Joint placement along each finger's axis (the tip, the axis and the width are measured on the
// finger's band). PIP: expected at `pip_fw` finger widths from the tip (and, when both gaps beside
// the finger are open, also at `pip_ratio` of the tip-to-gap length L; the two are averaged), then
// placed on the dorsal skin creases of the knuckle (how annotators and clinicians locate it),
// weighing the crease evidence against that expectation with a spread of `crease_search_fw`. DIP
// and MCP follow from the tip-to-PIP distance by the ratios of the phalanges (distal + nail soft
// tissue : middle : proximal), averaged by `mcp_gap_weight` with `mcp_gap_fw` beyond the level of
// open gaps (alone without a band).
// Anatomical basis: Buryanov A., Kotiuk V., "Proportions of hand segments", Int. J. Morphol.
// 28(3):755-758, 2010 (distal : middle : proximal phalanx, mm, for II-V: 15.8:22.4:39.8,
// 17.4:26.3:44.6, 17.3:25.7:41.4, 16.0:18.1:32.7) with ~3 mm of pulp beyond the distal phalanx. The
// pip_fw, pip_ratio, mcp_of_pip and thumb constants are medians over the person-made 11k labels in
// ../shared/data, not fitted per image. Split-half check by subject (12 / 11 subjects): the
// medians of the two halves differ by at most 0.18 FW (middle_pip_fw 2.66 / 2.84) and 0.04 in the
// ratios, and each half detected with the other half's medians scores as with its own (MCP+PIP
// within 0.5 FW: white table 72.1 / 72.1 % and 85.8 / 85.8 %, dark table 73.3 / 72.1 % and
// 93.2 / 94.1 %).
struct JointOptions {
  std::array<double, 4> pip_fw = {2.40, 2.75, 2.61, 2.06};      // tip->PIP in FW, index..little
  std::array<double, 4> pip_ratio = {0.65, 0.63, 0.66, 0.72};   // tip->PIP / L (open gaps only)
  std::array<double, 4> dip_of_pip = {0.46, 0.44, 0.44, 0.51};  // tip->DIP / tip->PIP (anatomy)
  std::array<double, 4> mcp_of_pip = {0.91, 0.91, 0.87, 0.83};  // PIP->MCP / tip->PIP (anatomy)
  double mcp_gap_fw = 0.9;      // MCP beyond the level of its open gaps, FW (labels' median)
  double mcp_gap_weight = 0.4;  // weight of that gap-based MCP against the PIP-based one, where
                                // both gaps beside the finger are open (0 = PIP-based only)
  double crease_search_fw =
      0.35;                    // spread of the PIP's expected place along the finger, FW: the
                               // PIP moves onto the creases within about 3.5 times this (0 = off)
  double thumb_ip_fw = 1.37;   // thumb tip->IP along its centre line, FW
  double thumb_mcp_fw = 2.70;  // thumb tip->MCP along its centre line, FW
  double web_trace_fw = 5.0;   // how far a web between long fingers is followed beyond the
                               // outline's notch, FW (0: the web is the notch)
};

// Plausibility of the detected hand. Finger lengths are tip-to-MCP distances of the detected
// joints; the ranges are anatomical, several standard deviations wide around the person-made 11k
// labels in
// ../shared/data (index/middle 0.89 +- 0.03, ring/middle 0.94 +- 0.02, little/middle 0.74 +- 0.04,
// little/index 0.82 +- 0.05, at most 0.95; middle 5.3 +- 0.4 FW, neighbouring MCPs at least 0.74 FW
// apart), so that a hand is refused when a joint is misplaced, not for its build.
struct VerificationOptions {
  bool enabled = true;
  double joint_outside_tolerance_fw = 0.25;  // how far outside the hand area a joint may lie, FW
  double min_mcp_separation_fw = 0.45;       // neighbouring MCPs closer than this overlap, FW
  double max_finger_spread_deg = 75.0;       // widest angle between neighbouring long fingers
  // Widest angle between the thumb (MCP to tip) and the index finger. Lying flat, the thumb swings
  // away from the index in the plane of the palm (radial abduction of its metacarpal, about 50 to
  // 60 degrees at most in healthy hands) but cannot point back past the perpendicular towards the
  // wrist; the labelled photos reach 59 degrees. A "thumb" beyond this is a bump of the wrist or
  // sleeve taken for one while the real thumb lies tucked against the hand.
  double max_thumb_spread_deg = 90.0;
  std::array<double, 2> little_to_middle = {0.55, 0.92};  // plausible tip-to-MCP length ratios
  std::array<double, 2> index_to_middle = {0.72, 1.05};
  std::array<double, 2> ring_to_middle = {0.82, 1.08};
  // The little finger is shorter than the index. The ranges against the middle finger above allow a
  // little finger up to 1.28 times the index; a hand taken the wrong way round (each finger taken
  // for its mirror image) or a little finger's MCP placed too far towards the wrist passes them.
  double little_to_index_max = 1.0;
  std::array<double, 2> finger_width_ratio = {0.55, 1.8};  // each finger width / median width
  std::array<double, 2> middle_length_fw = {3.5, 7.5};     // middle finger tip to MCP, FW
  std::array<double, 2> tip_distance_r = {1.0, 5.0};       // tip to palm centre, in palm radii
  std::array<double, 2> mcp_distance_r = {0.0, 2.2};       // MCP to palm centre, in palm radii
};

struct DetectorOptions {
  SegmentationOptions segmentation;
  HandFrameOptions hand_frame;
  TipsGapsOptions tips_gaps;
  JointOptions joints;
  VerificationOptions verification;

  // Throws Error(InvalidOptions) naming the first parameter outside its range.
  void check() const;

  // YAML (OpenCV FileStorage). Keys are "<group>.<name>" under the top-level map; missing keys
  // keep their defaults, unknown keys are refused (a typo must not silently do nothing).
  // Throws Error(FileNotFound / InvalidOptions) naming the file and the key.
  static DetectorOptions load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;  // atomically; throws Error(WriteFailed)
  std::string toYaml() const;
  static DetectorOptions fromYaml(const std::string& text, const std::string& subject);
};

// One tunable scalar of DetectorOptions (array entries are listed one by one).
struct ParameterInfo {
  enum class Type { Real, Integer, Boolean };
  std::string key;          // "segmentation.ratio_threshold"; group is the part before the dot
  std::string description;  // English, one line; the UI has its own translated labels by key
  std::string unit;         // "proc px", "FW", "ratio", "grey levels", "deg", ""
  Type type = Type::Real;
  double min = 0.0, max = 1.0;
  double (*get)(const DetectorOptions&) = nullptr;
  void (*set)(DetectorOptions&, double) = nullptr;
  std::string_view group() const { return std::string_view(key).substr(0, key.find('.')); }
};

// All parameters in display order.
std::span<const ParameterInfo> parameterTable();

}  // namespace fj::core
