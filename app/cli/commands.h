// The subcommands of fingerjoint-cli. Each returns the process exit code: 0 success, 1 some inputs
// failed (reported per input), 2 the command could not run at all (bad arguments or options).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace fj::cli {

struct DetectArgs {
  std::vector<std::string> images;
  std::optional<std::filesystem::path> background;
  std::optional<std::filesystem::path> options_file;
  bool no_verify = false;
  bool palm_up = false;
  std::filesystem::path json_out;
  std::optional<std::filesystem::path> overlay_dir;
};
int runDetect(const DetectArgs& args, std::ostream& err);

// `eval`: runs the detector over a labelled dataset and writes report.json, per_joint.csv,
// report.md, plots and worst-case overlays (and jitter.csv for a sequence) into report_dir.
// Exit code 1 when some images were missing or unreadable (listed in the report).
struct EvalArgs {
  std::filesystem::path labels;
  std::optional<std::filesystem::path> images_dir;
  std::optional<std::filesystem::path> background;
  std::optional<std::filesystem::path> options_file;
  bool no_verify = false;
  std::optional<std::filesystem::path> boxes;
  std::optional<std::filesystem::path> subjects;
  std::optional<std::filesystem::path> backgrounds_dir;
  bool sequence = false;
  bool no_plots = false;
  int worst = 10;
  std::vector<std::string> split_by;  // extra per-image label fields to split the results by
  std::filesystem::path report_dir;
};
int runEval(const EvalArgs& args, std::ostream& out, std::ostream& err);

// `synth`: synthetic hands with ground truth (core/synth). Values arrive as the user typed them and
// are validated by runSynth, which reports a bad one in one line and returns 2.
struct SynthArgs {
  std::string count = "1";
  std::string seed = "1";
  std::string size = "1024x768";
  std::string table = "mixed";  // dark, light or mixed
  bool stereo = false;
  bool sequence = false;
  std::string motion_blur = "0";  // probability per frame
  std::string noise = "2";        // sensor noise sigma, grey levels
  std::string touching = "0.15";  // probability per neighbouring pair of long fingers
  std::string partial = "0";      // probability of a hand partly outside the view
  std::string boards = "12";      // stereo: calibration board pairs
  bool charuco = false;           // stereo: also ChArUco board pairs
  bool overwrite = false;         // write into a folder that is not empty
  std::filesystem::path out = "synth";
};
int runSynth(const SynthArgs& args, std::ostream& out, std::ostream& err);
// `detect-stereo`: detects the hand in stereo pairs, triangulates the joints and computes the scan
// targets; writes the stereo JSON (README, "Stereo and the robot interface"). With `truth` (a
// synthetic truth.json) the calibration, backgrounds and pairs default to those of the truth file
// and the 3D accuracy is printed. Exit code 1 when some pairs could not be processed.
struct DetectStereoArgs {
  std::optional<std::filesystem::path> calibration;
  std::optional<std::filesystem::path> background_left, background_right;
  std::optional<std::filesystem::path> options_file;
  std::optional<std::filesystem::path> truth;
  std::vector<std::string> images;  // LEFT RIGHT [LEFT RIGHT ...]
  bool no_verify = false;
  bool no_rectify = false;
  bool no_refine = false;
  bool verbose = false;  // print every joint of every pair (default: only for a single pair)
  std::filesystem::path json_out;
};
int runDetectStereo(const DetectStereoArgs& args, std::ostream& out, std::ostream& err);

// `calibrate`: intrinsic and stereo calibration from board image pairs; writes the calibration
// YAML (and ROS camera_info files with `ros_dir`) and prints the per-pair report.
struct CalibrateArgs {
  std::filesystem::path pairs_dir;
  std::string board;  // chessboard:9x6:25mm or charuco:10x7:25mm:18mm[:DICT_4X4_50]
  std::filesystem::path out;
  std::optional<std::filesystem::path> ros_dir;
  std::optional<std::string> table_pair;             // name of the pair whose board lies flat
  std::optional<std::filesystem::path> robot;        // table_to_robot 4x4 file
  std::optional<std::filesystem::path> report_json;  // the per-pair report as JSON
};
int runCalibrate(const CalibrateArgs& args, std::ostream& out, std::ostream& err);

// `import-ros`: the stereo calibration of a rectified pair of ROS camera_info files (baseline in
// metres, as ROS writes it) with the table frame (table_to_left, 4x4, mm: camera_info has none)
// and optionally the robot frame, written as the calibration YAML.
struct ImportRosArgs {
  std::filesystem::path left, right;           // camera_info YAML of the left and right camera
  std::filesystem::path table;                 // table_to_left 4x4 transform file
  std::optional<std::filesystem::path> robot;  // table_to_robot 4x4 file (default identity)
  std::filesystem::path out;
};
int runImportRos(const ImportRosArgs& args, std::ostream& out, std::ostream& err);

// compare-labels A B: per-joint disagreement of two labels files (COCO, or the JSON of detect).
struct CompareLabelsArgs {
  std::filesystem::path a, b;
  std::optional<std::filesystem::path> json_out;
};
int runCompareLabels(const CompareLabelsArgs& args, std::ostream& out, std::ostream& err);

}  // namespace fj::cli
