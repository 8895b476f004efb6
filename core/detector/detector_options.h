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
  double chroma_threshold = 0.055;  // change of chromaticity (r,g,b)/sum that also marks a pixel
                                    // as hand: catches nails and pale skin on a white table that
                                    // differ in colour but hardly in intensity (shadows do not)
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
  double min_tip_prominence = 0.04;   // fraction of the palm radius a tip must rise above its gaps
  double min_tip_distance = 1.05;   // fraction of the palm radius a tip lies beyond the palm centre
  double touching_gap_depth = 0.9;  // gaps shallower than this many FW (from the tip chord) are
                                    // treated as touching fingers and extended along the valley
  double valley_max_length = 2.5;   // how far a gap may be extended, FW
};

// Joint placement along each finger vector (the tip and the finger's centre line are measured).
// PIP: expected at `pip_fw` finger widths from the tip (and, when both gaps beside the finger are
// open, also at `pip_ratio` of the tip-to-gap length L; the two are averaged), then moved onto the
// darkest crease line across the finger within `crease_search_fw` (the PIP's dorsal skin creases,
// which is how annotators and clinicians locate it). DIP and MCP follow from the measured tip-PIP
// distance by the ratios of the phalanges (distal + nail soft tissue : middle : proximal); the MCP
// is averaged with `mcp_gap_fw` beyond the level of open gaps.
// Anatomical basis: Buryanov A., Kotiuk V., "Proportions of hand segments", Int. J. Morphol.
// 28(3):755-758, 2010 (distal : middle : proximal phalanx, mm, for II-V: 15.8:22.4:39.8,
// 17.4:26.3:44.6, 17.3:25.7:41.4, 16.0:18.1:32.7) with ~3 mm of pulp beyond the distal phalanx. The
// finger-width constants were measured as medians over the person-made 11k labels in ../shared/data
// (see the README's results section for a cross-validation by subject), not fitted per image.
struct JointOptions {
  std::array<double, 4> pip_fw = {2.40, 2.75, 2.61, 2.06};      // tip->PIP in FW, index..little
  std::array<double, 4> pip_ratio = {0.65, 0.63, 0.66, 0.72};   // tip->PIP / L (open gaps only)
  std::array<double, 4> dip_of_pip = {0.46, 0.44, 0.44, 0.51};  // tip->DIP / tip->PIP (anatomy)
  std::array<double, 4> mcp_of_pip = {0.91, 0.91, 0.87, 0.83};  // PIP->MCP / tip->PIP (anatomy)
  double mcp_gap_fw = 0.9;        // MCP beyond the level of its open gaps, FW
  double crease_search_fw = 0.6;  // how far the PIP may move onto a skin crease, FW (0 = off)
  double thumb_ip_fw = 1.37;      // thumb tip->IP along its centre line, FW
  double thumb_mcp_fw = 2.70;     // thumb tip->MCP along its centre line, FW
};

struct VerificationOptions {
  bool enabled = true;
  double joint_outside_tolerance_fw = 0.25;  // how far outside the hand area a joint may lie, FW
  double min_mcp_separation_fw = 0.45;       // neighbouring MCPs closer than this overlap, FW
  double max_finger_spread_deg = 75.0;       // widest angle between neighbouring long fingers
  std::array<double, 2> little_to_middle = {0.45, 0.95};  // plausible length ratio range
  std::array<double, 2> index_to_middle = {0.65, 1.15};
  std::array<double, 2> ring_to_middle = {0.70, 1.15};
  std::array<double, 2> finger_width_ratio = {0.55, 1.8};  // each finger width / median width
  std::array<double, 2> middle_length_fw = {2.2, 7.0};     // middle finger length L in FW
  std::array<double, 2> tip_distance_r = {1.2, 6.0};       // tip to palm centre, in palm radii
  std::array<double, 2> mcp_distance_r = {0.2, 3.0};       // MCP to palm centre, in palm radii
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
