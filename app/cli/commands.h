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

// compare-labels A B: per-joint disagreement of two labels files (COCO, or the JSON of detect).
struct CompareLabelsArgs {
  std::filesystem::path a, b;
  std::optional<std::filesystem::path> json_out;
};
int runCompareLabels(const CompareLabelsArgs& args, std::ostream& out, std::ostream& err);

}  // namespace fj::cli
