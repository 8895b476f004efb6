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
  std::filesystem::path report_dir;
};
int runEval(const EvalArgs& args, std::ostream& out, std::ostream& err);

}  // namespace fj::cli
