// QSettings keys of the labelling tool (INI, organisation "FingerJoint"). They belong with the
// application's other keys in ui/settings_keys.h once the labelling library is merged there; the
// names are prefixed so that both can live in fj::ui::keys.
#pragma once

namespace fj::ui::keys {

inline constexpr char kLabellingLastFolder[] = "labelling/last_folder";
inline constexpr char kLabellingPointSet[] = "labelling/point_set";  // "project15" or "full21"
inline constexpr char kLabellingMagnifier[] = "labelling/magnifier";
inline constexpr char kLabellingPointNames[] = "labelling/point_names";
inline constexpr char kLabellingAutoPrefill[] = "labelling/auto_prefill";
inline constexpr char kLabellingSplitter[] = "labelling/splitter_state";
inline constexpr char kLabellingFilter[] = "labelling/image_filter";

}  // namespace fj::ui::keys
