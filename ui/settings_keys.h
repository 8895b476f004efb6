// Every QSettings key of the application, in one place (INI format, organisation "FingerJoint").
#pragma once

namespace fj::ui::keys {

inline constexpr char kMainGeometry[] = "window/main_geometry";
inline constexpr char kMainState[] = "window/main_state";
inline constexpr char kPatientGeometry[] = "window/patient_geometry";
inline constexpr char kPatientScreen[] = "patient/screen";
inline constexpr char kPatientFullScreen[] = "patient/full_screen";
inline constexpr char kPatientMirror[] = "patient/mirror";
inline constexpr char kSpeech[] = "patient/speech";
// Language codes ("da", "de", "en"); empty or absent: the operator's follows the system locale,
// the patient's follows the operator's.
inline constexpr char kPatientLanguage[] = "patient/language";
inline constexpr char kLanguage[] = "ui/language";
inline constexpr char kLastSource[] = "source/last_kind";    // demo, camera, video, folder
inline constexpr char kLastCamera[] = "source/last_camera";  // device index or path
inline constexpr char kCameraWidth[] = "source/camera_width";
inline constexpr char kCameraHeight[] = "source/camera_height";
inline constexpr char kCameraFps[] = "source/camera_fps";
inline constexpr char kLastVideo[] = "source/last_video";
inline constexpr char kLastFolder[] = "source/last_folder";
inline constexpr char kFolderFps[] = "source/folder_fps";
inline constexpr char kLastSessionDir[] = "session/last_dir";
inline constexpr char kLastLabelsDir[] = "labels/last_dir";
inline constexpr char kDetectorOptionsYaml[] = "detector/options_yaml";
inline constexpr char kStabilityTolerancePx[] = "stability/tolerance_px";
inline constexpr char kStabilityToleranceMm[] = "stability/tolerance_mm";
inline constexpr char kStabilityHoldS[] = "stability/hold_time_s";
inline constexpr char kStabilityMinFrames[] = "stability/min_frames";
inline constexpr char kLayers[] = "view/layers";
inline constexpr char kFirstRunDone[] = "app/first_run_done";
inline constexpr char kStereoCalibration[] = "stereo/calibration_file";  // loaded at start
inline constexpr char kStereoPairsDir[] = "stereo/last_pairs_dir";
inline constexpr char kStereoBoard[] = "stereo/board";  // e.g. chessboard:9x6:25mm
inline constexpr char kLastTargetsDir[] = "stereo/last_targets_dir";
inline constexpr char kRobotPublish[] = "robot/publish";  // bool, default false (off)
inline constexpr char kRobotAddress[] = "robot/address";  // default 127.0.0.1
inline constexpr char kRobotPort[] = "robot/port";        // default 47800; 0: any free port

// The labelling tool (ui/labelling).
inline constexpr char kLabellingLastFolder[] = "labelling/last_folder";
inline constexpr char kLabellingPointSet[] = "labelling/point_set";  // "project15" or "full21"
inline constexpr char kLabellingMagnifier[] = "labelling/magnifier";
inline constexpr char kLabellingPointNames[] = "labelling/point_names";
inline constexpr char kLabellingAutoPrefill[] = "labelling/auto_prefill";
inline constexpr char kLabellingSplitter[] = "labelling/splitter_state";
inline constexpr char kLabellingFilter[] = "labelling/image_filter";

}  // namespace fj::ui::keys
