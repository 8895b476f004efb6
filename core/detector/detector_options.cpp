#include "detector/detector_options.h"

#include <cmath>
#include <opencv2/core.hpp>
#include <set>
#include <sstream>

#include "detector/atomic_file.h"
#include "detector/errors.h"

namespace fj::core {
namespace {

using T = ParameterInfo::Type;

// FJ_PARAM(member path, key, type, min, max, unit, description)
#define FJ_PARAM(path, key, type, lo, hi, unit, desc)                                   \
  ParameterInfo {                                                                       \
    key, desc, unit, type, lo, hi,                                                      \
        [](const DetectorOptions& o) -> double { return static_cast<double>(o.path); }, \
        [](DetectorOptions& o, double v) {                                              \
          o.path = static_cast<std::remove_reference_t<decltype(o.path)>>(              \
              type == T::Integer ? std::lround(v) : v);                                 \
        }                                                                               \
  }
#define FJ_BOOL(path, key, desc)                                               \
  ParameterInfo {                                                              \
    key, desc, "", T::Boolean, 0, 1,                                           \
        [](const DetectorOptions& o) -> double { return o.path ? 1.0 : 0.0; }, \
        [](DetectorOptions& o, double v) { o.path = v != 0.0; }                \
  }

const std::vector<ParameterInfo>& table() {
  static const std::vector<ParameterInfo> params = {
      // Segmentation
      FJ_PARAM(segmentation.processing_width_px, "segmentation.processing_width_px", T::Integer, 64,
               4096, "px",
               "Frames wider than about 1.5 times this are decimated by an integer factor"),
      FJ_PARAM(segmentation.ratio_threshold, "segmentation.ratio_threshold", T::Real, 1.01, 4.0,
               "ratio", "Rate of change t: a colour channel changed when max(a,b)/min(a,b) > t"),
      FJ_PARAM(segmentation.ratio_offset, "segmentation.ratio_offset", T::Real, 0.0, 64.0,
               "grey levels",
               "Added to both values before the ratio, to ignore noise on dark tables"),
      FJ_PARAM(segmentation.min_change, "segmentation.min_change", T::Real, 1.0, 765.0,
               "grey levels",
               "Summed change of the changed channels that makes a pixel part of the hand"),
      FJ_PARAM(segmentation.noise_factor, "segmentation.noise_factor", T::Real, 0.0, 50.0, "sigma",
               "The change threshold is raised to this many noise sigmas of the frame"),
      FJ_PARAM(segmentation.chroma_threshold, "segmentation.chroma_threshold", T::Real, 0.0, 1.0,
               "chromaticity",
               "Colour change that marks a pixel as hand even without a large "
               "intensity change (0 switches it off)"),
      FJ_PARAM(segmentation.chroma_noise_factor, "segmentation.chroma_noise_factor", T::Real, 0.0,
               50.0, "sigma",
               "The colour change must also exceed this many noise sigmas of the chromaticity"),
      FJ_PARAM(segmentation.shadow_chroma_threshold, "segmentation.shadow_chroma_threshold",
               T::Real, 0.0, 1.0, "chromaticity",
               "A pixel darker than the stored empty table in every channel whose colour differs "
               "from the table's by less than this is a cast shadow, not hand (0 switches it "
               "off; not used when the table is estimated from the frame)"),
      FJ_PARAM(segmentation.shadow_min_brightness, "segmentation.shadow_min_brightness", T::Real,
               0.0, 1.0, "ratio",
               "A shadow keeps at least this share of the table's brightness"),
      FJ_PARAM(segmentation.core_ratio_threshold, "segmentation.core_ratio_threshold", T::Real,
               1.01, 8.0, "ratio",
               "A channel ratio beyond this marks certain hand (seed of the boundary refinement)"),
      FJ_BOOL(segmentation.refine_boundary, "segmentation.refine_boundary",
              "Move the hand boundary onto the strongest edge (removes soft shadows, keeps pale "
              "nails)"),
      FJ_PARAM(segmentation.fill_median_ksize, "segmentation.fill_median_ksize", T::Integer, 1, 15,
               "proc px", "Median filter size for filling dark gaps near the hand (odd; 1 = off)"),
      FJ_PARAM(segmentation.fill_dark_level, "segmentation.fill_dark_level", T::Real, 0.0, 255.0,
               "grey levels", "Pixels near the hand darker than this may be filled by the median"),
      FJ_PARAM(segmentation.min_hand_area_fraction, "segmentation.min_hand_area_fraction", T::Real,
               0.001, 0.9, "fraction", "Smallest hand area, as a fraction of the image area"),
      FJ_PARAM(segmentation.border_fraction, "segmentation.border_fraction", T::Real, 0.005, 0.25,
               "fraction",
               "Width of the border band that estimates the table without a background frame"),
      // Hand frame
      FJ_PARAM(hand_frame.wrist_width_ratio, "hand_frame.wrist_width_ratio", T::Real, 0.3, 1.0,
               "ratio", "A narrowing below this fraction of the palm width is taken as the wrist"),
      FJ_PARAM(hand_frame.border_contact_fraction, "hand_frame.border_contact_fraction", T::Real,
               0.0, 2.0, "ratio",
               "Contact with the image edge longer than this fraction of the palm "
               "width marks the forearm side"),
      FJ_BOOL(hand_frame.palm_faces_camera, "hand_frame.palm_faces_camera",
              "The palm faces the camera (flips left and right)"),
      // Tips and gaps
      FJ_PARAM(tips_gaps.contour_smoothing_px, "tips_gaps.contour_smoothing_px", T::Real, 0.0, 10.0,
               "proc px", "Gaussian smoothing of the hand contour before the tip search"),
      FJ_PARAM(tips_gaps.min_tip_prominence, "tips_gaps.min_tip_prominence", T::Real, 0.01, 2.0,
               "palm radii", "How far a fingertip cap's apex must rise above the chord of its arc"),
      FJ_PARAM(tips_gaps.min_tip_turn_deg, "tips_gaps.min_tip_turn_deg", T::Real, 20.0, 180.0,
               "deg", "How far the outline must turn around a fingertip cap"),
      FJ_PARAM(tips_gaps.min_tip_distance, "tips_gaps.min_tip_distance", T::Real, 0.5, 5.0,
               "palm radii", "How far from the palm centre a fingertip must lie"),
      FJ_PARAM(tips_gaps.touching_gap_depth, "tips_gaps.touching_gap_depth", T::Real, 0.0, 5.0,
               "FW", "Gaps shallower than this are taken as touching fingers and extended"),
      FJ_PARAM(tips_gaps.valley_max_length, "tips_gaps.valley_max_length", T::Real, 0.0, 6.0, "FW",
               "How far a gap between touching fingers may be extended along the valley"),
      // Joints
      FJ_PARAM(joints.pip_fw[0], "joints.index_pip_fw", T::Real, 0.5, 6.0, "FW",
               "Index: tip to PIP"),
      FJ_PARAM(joints.pip_fw[1], "joints.middle_pip_fw", T::Real, 0.5, 6.0, "FW",
               "Middle: tip to PIP"),
      FJ_PARAM(joints.pip_fw[2], "joints.ring_pip_fw", T::Real, 0.5, 6.0, "FW", "Ring: tip to PIP"),
      FJ_PARAM(joints.pip_fw[3], "joints.little_pip_fw", T::Real, 0.5, 6.0, "FW",
               "Little: tip to PIP"),
      FJ_PARAM(joints.pip_ratio[0], "joints.index_pip_ratio", T::Real, 0.2, 1.0, "of L",
               "Index: tip to PIP over the tip-to-gap length"),
      FJ_PARAM(joints.pip_ratio[1], "joints.middle_pip_ratio", T::Real, 0.2, 1.0, "of L",
               "Middle: tip to PIP over the tip-to-gap length"),
      FJ_PARAM(joints.pip_ratio[2], "joints.ring_pip_ratio", T::Real, 0.2, 1.0, "of L",
               "Ring: tip to PIP over the tip-to-gap length"),
      FJ_PARAM(joints.pip_ratio[3], "joints.little_pip_ratio", T::Real, 0.2, 1.0, "of L",
               "Little: tip to PIP over the tip-to-gap length"),
      FJ_PARAM(joints.dip_of_pip[0], "joints.index_dip_of_pip", T::Real, 0.1, 0.9, "ratio",
               "Index: tip to DIP over tip to PIP"),
      FJ_PARAM(joints.dip_of_pip[1], "joints.middle_dip_of_pip", T::Real, 0.1, 0.9, "ratio",
               "Middle: tip to DIP over tip to PIP"),
      FJ_PARAM(joints.dip_of_pip[2], "joints.ring_dip_of_pip", T::Real, 0.1, 0.9, "ratio",
               "Ring: tip to DIP over tip to PIP"),
      FJ_PARAM(joints.dip_of_pip[3], "joints.little_dip_of_pip", T::Real, 0.1, 0.9, "ratio",
               "Little: tip to DIP over tip to PIP"),
      FJ_PARAM(joints.mcp_of_pip[0], "joints.index_mcp_of_pip", T::Real, 0.3, 2.0, "ratio",
               "Index: PIP to MCP over tip to PIP"),
      FJ_PARAM(joints.mcp_of_pip[1], "joints.middle_mcp_of_pip", T::Real, 0.3, 2.0, "ratio",
               "Middle: PIP to MCP over tip to PIP"),
      FJ_PARAM(joints.mcp_of_pip[2], "joints.ring_mcp_of_pip", T::Real, 0.3, 2.0, "ratio",
               "Ring: PIP to MCP over tip to PIP"),
      FJ_PARAM(joints.mcp_of_pip[3], "joints.little_mcp_of_pip", T::Real, 0.3, 2.0, "ratio",
               "Little: PIP to MCP over tip to PIP"),
      FJ_PARAM(joints.mcp_gap_fw, "joints.mcp_gap_fw", T::Real, 0.0, 3.0, "FW",
               "MCP beyond the level of its open gaps"),
      FJ_PARAM(joints.mcp_gap_weight, "joints.mcp_gap_weight", T::Real, 0.0, 1.0, "weight",
               "Weight of the gap-based MCP against the PIP-based one where the gaps are open"),
      FJ_PARAM(joints.crease_search_fw, "joints.crease_search_fw", T::Real, 0.0, 2.0, "FW",
               "Spread of the PIP's expected place: it moves onto the knuckle's skin creases "
               "within about 3.5 times this (0 = off)"),
      FJ_PARAM(joints.thumb_ip_fw, "joints.thumb_ip_fw", T::Real, 0.3, 4.0, "FW",
               "Thumb: tip to IP along its centre line"),
      FJ_PARAM(joints.thumb_mcp_fw, "joints.thumb_mcp_fw", T::Real, 0.6, 8.0, "FW",
               "Thumb: tip to MCP along its centre line"),
      FJ_PARAM(joints.web_trace_fw, "joints.web_trace_fw", T::Real, 0.0, 8.0, "FW",
               "How far the web between two long fingers is followed beyond the outline's notch, "
               "along the dark slit or crease between them (0 = the web is the notch)"),
      // Verification
      FJ_BOOL(verification.enabled, "verification.enabled", "Reject implausible hands"),
      FJ_PARAM(verification.joint_outside_tolerance_fw, "verification.joint_outside_tolerance_fw",
               T::Real, 0.0, 3.0, "FW", "How far outside the hand area a joint may lie"),
      FJ_PARAM(verification.min_mcp_separation_fw, "verification.min_mcp_separation_fw", T::Real,
               0.0, 3.0, "FW", "Neighbouring MCP joints closer than this overlap"),
      FJ_PARAM(verification.max_finger_spread_deg, "verification.max_finger_spread_deg", T::Real,
               5.0, 180.0, "deg", "Widest plausible angle between neighbouring long fingers"),
      FJ_PARAM(verification.max_thumb_spread_deg, "verification.max_thumb_spread_deg", T::Real,
               5.0, 180.0, "deg",
               "Widest plausible angle between the thumb (MCP to tip) and the index finger"),
      FJ_PARAM(verification.little_to_middle[0], "verification.little_to_middle_min", T::Real, 0.1,
               2.0, "ratio", "Shortest plausible little/middle tip-to-MCP length ratio"),
      FJ_PARAM(verification.little_to_middle[1], "verification.little_to_middle_max", T::Real, 0.1,
               2.0, "ratio", "Longest plausible little/middle tip-to-MCP length ratio"),
      FJ_PARAM(verification.index_to_middle[0], "verification.index_to_middle_min", T::Real, 0.1,
               2.0, "ratio", "Shortest plausible index/middle tip-to-MCP length ratio"),
      FJ_PARAM(verification.index_to_middle[1], "verification.index_to_middle_max", T::Real, 0.1,
               2.0, "ratio", "Longest plausible index/middle tip-to-MCP length ratio"),
      FJ_PARAM(verification.ring_to_middle[0], "verification.ring_to_middle_min", T::Real, 0.1, 2.0,
               "ratio", "Shortest plausible ring/middle tip-to-MCP length ratio"),
      FJ_PARAM(verification.ring_to_middle[1], "verification.ring_to_middle_max", T::Real, 0.1, 2.0,
               "ratio", "Longest plausible ring/middle tip-to-MCP length ratio"),
      FJ_PARAM(verification.little_to_index_max, "verification.little_to_index_max", T::Real, 0.1,
               2.0, "ratio", "Longest plausible little/index tip-to-MCP length ratio"),
      FJ_PARAM(verification.finger_width_ratio[0], "verification.finger_width_ratio_min", T::Real,
               0.1, 1.0, "ratio", "Narrowest plausible finger, relative to the median width"),
      FJ_PARAM(verification.finger_width_ratio[1], "verification.finger_width_ratio_max", T::Real,
               1.0, 5.0, "ratio", "Widest plausible finger, relative to the median width"),
      FJ_PARAM(verification.middle_length_fw[0], "verification.middle_length_fw_min", T::Real, 0.5,
               20.0, "FW", "Shortest plausible middle finger, tip to MCP"),
      FJ_PARAM(verification.middle_length_fw[1], "verification.middle_length_fw_max", T::Real, 0.5,
               20.0, "FW", "Longest plausible middle finger, tip to MCP"),
      FJ_PARAM(verification.tip_distance_r[0], "verification.tip_distance_min", T::Real, 0.0, 20.0,
               "palm radii", "Nearest plausible fingertip to the palm centre"),
      FJ_PARAM(verification.tip_distance_r[1], "verification.tip_distance_max", T::Real, 0.0, 20.0,
               "palm radii", "Farthest plausible fingertip from the palm centre"),
      FJ_PARAM(verification.mcp_distance_r[0], "verification.mcp_distance_min", T::Real, 0.0, 20.0,
               "palm radii", "Nearest plausible MCP joint to the palm centre"),
      FJ_PARAM(verification.mcp_distance_r[1], "verification.mcp_distance_max", T::Real, 0.0, 20.0,
               "palm radii", "Farthest plausible MCP joint from the palm centre"),
  };
  return params;
}

#undef FJ_PARAM
#undef FJ_BOOL

std::string formatValue(const ParameterInfo& p, double v) {
  std::ostringstream ss;
  if (p.type == T::Real)
    ss << v;
  else
    ss << std::lround(v);
  return ss.str();
}

}  // namespace

std::span<const ParameterInfo> parameterTable() {
  return table();
}

void DetectorOptions::check() const {
  for (const auto& p : table()) {
    const double v = p.get(*this);
    if (!std::isfinite(v) || v < p.min || v > p.max)
      throw Error(ErrorCode::InvalidOptions, p.key,
                  "value " + formatValue(p, v) + " is outside the valid range [" +
                      formatValue(p, p.min) + ", " + formatValue(p, p.max) + "]");
  }
  if (segmentation.fill_median_ksize % 2 == 0)
    throw Error(ErrorCode::InvalidOptions, "segmentation.fill_median_ksize", "must be odd");
  auto ordered = [](const std::array<double, 2>& r, const char* key) {
    if (r[0] > r[1]) throw Error(ErrorCode::InvalidOptions, key, "minimum exceeds maximum");
  };
  ordered(verification.little_to_middle, "verification.little_to_middle");
  ordered(verification.index_to_middle, "verification.index_to_middle");
  ordered(verification.ring_to_middle, "verification.ring_to_middle");
  ordered(verification.middle_length_fw, "verification.middle_length_fw");
  ordered(verification.finger_width_ratio, "verification.finger_width_ratio");
  ordered(verification.tip_distance_r, "verification.tip_distance");
  ordered(verification.mcp_distance_r, "verification.mcp_distance");
  if (joints.thumb_ip_fw >= joints.thumb_mcp_fw)
    throw Error(ErrorCode::InvalidOptions, "joints.thumb_ip_fw",
                "must be less than joints.thumb_mcp_fw");
}

std::string DetectorOptions::toYaml() const {
  cv::FileStorage fs(
      ".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  fs.writeComment("FingerJoint detector options. Keys are <stage>.<parameter>; see the README.");
  fs << "fingerjoint_detector_options"
     << "{";
  fs << "version" << 1;
  std::string group;
  for (const auto& p : table()) {
    if (p.group() != group) {
      if (!group.empty()) fs << "}";
      group = std::string(p.group());
      fs << group << "{";
    }
    const std::string name = p.key.substr(p.key.find('.') + 1);
    const double v = p.get(*this);
    if (p.type == T::Real)
      fs << name << v;
    else
      fs << name << static_cast<int>(std::lround(v));
  }
  if (!group.empty()) fs << "}";
  fs << "}";
  return fs.releaseAndGetString();
}

DetectorOptions DetectorOptions::fromYaml(const std::string& text, const std::string& subject) {
  DetectorOptions o;
  // OpenCV reads YAML only behind its own "%YAML:1.0" line; hand-written files rarely have it.
  std::string yaml = preparedYaml(text, ErrorCode::InvalidOptions, subject);
  if (yaml.rfind("%YAML:", 0) != 0) {
    if (yaml.rfind("%YAML", 0) == 0) yaml = yaml.substr(std::min(yaml.size(), yaml.find('\n') + 1));
    yaml = "%YAML:1.0\n" + yaml;
  }
  cv::FileStorage fs;
  try {
    fs.open(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  } catch (const cv::Exception& e) {
    throw Error(ErrorCode::InvalidOptions, subject, std::string("not valid YAML: ") + e.err);
  }
  if (!fs.isOpened()) throw Error(ErrorCode::InvalidOptions, subject, "not valid YAML");
  const cv::FileNode root = fs["fingerjoint_detector_options"];
  if (root.empty() || !root.isMap())
    throw Error(ErrorCode::InvalidOptions, subject,
                "missing the top-level map 'fingerjoint_detector_options'");
  std::set<std::string> groups, seen_groups, seen_keys;
  for (const auto& p : table()) groups.insert(std::string(p.group()));
  for (auto it = root.begin(); it != root.end(); ++it) {
    const cv::FileNode group = *it;
    const std::string gname = group.name();
    if (gname == "version") {
      if (!group.isInt() || static_cast<int>(group) != 1)
        throw Error(ErrorCode::InvalidOptions, subject, "unsupported options version");
      continue;
    }
    if (!groups.count(gname))
      throw Error(ErrorCode::InvalidOptions, subject, "unknown option group '" + gname + "'");
    if (!group.isMap())
      throw Error(ErrorCode::InvalidOptions, subject,
                  "option group '" + gname + "' must be a map of 'name: value' lines, found " +
                      (group.isSeq() ? "a sequence" : "a single value"));
    if (!seen_groups.insert(gname).second)
      throw Error(ErrorCode::InvalidOptions, subject,
                  "option group '" + gname + "' is given twice");
    for (auto jt = group.begin(); jt != group.end(); ++jt) {
      const cv::FileNode value = *jt;
      const std::string key = gname + "." + value.name();
      const ParameterInfo* info = nullptr;
      for (const auto& p : table())
        if (p.key == key) info = &p;
      if (!info) throw Error(ErrorCode::InvalidOptions, subject, "unknown option '" + key + "'");
      if (!seen_keys.insert(key).second)
        throw Error(ErrorCode::InvalidOptions, subject, "option '" + key + "' is given twice");
      if (!value.isReal() && !value.isInt())
        throw Error(ErrorCode::InvalidOptions, subject, "option '" + key + "' must be a number");
      // The value as written, checked before it is stored (an integer option would otherwise
      // wrap a huge value round, a boolean take any number for "on").
      const double v = static_cast<double>(value);
      const auto written = [&] {
        std::ostringstream os;
        os.precision(15);
        os << v;
        return os.str();
      };
      if (info->type == ParameterInfo::Type::Boolean && v != 0.0 && v != 1.0)
        throw Error(ErrorCode::InvalidOptions, subject,
                    "option '" + key + "' must be 0 (off) or 1 (on), is " + written());
      if (info->type == ParameterInfo::Type::Integer &&
          (!std::isfinite(v) || v != std::floor(v) || v < info->min || v > info->max))
        throw Error(ErrorCode::InvalidOptions, subject,
                    "option '" + key + "' must be a whole number in [" +
                        std::to_string(static_cast<long long>(info->min)) + ", " +
                        std::to_string(static_cast<long long>(info->max)) + "], is " + written());
      info->set(o, v);
    }
  }
  try {
    o.check();
  } catch (const Error& invalid) {
    throw Error(ErrorCode::InvalidOptions, subject, invalid.what());
  }
  return o;
}

DetectorOptions DetectorOptions::load(const std::filesystem::path& path) {
  return fromYaml(readFile(path), path.string());
}

void DetectorOptions::save(const std::filesystem::path& path) const {
  writeFileAtomically(path, toYaml());
}

}  // namespace fj::core
