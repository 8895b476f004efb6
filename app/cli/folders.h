// Output folders of the CLI commands.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include "detector/errors.h"

namespace fj::cli {

// Creates `dir` and its parents (nothing for an empty path: the working folder). Throws
// Error(WriteFailed) naming the folder when it is not a folder afterwards.
inline void makeFolder(const std::filesystem::path& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw core::Error(core::ErrorCode::WriteFailed, dir.string(),
                      "cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
}

}  // namespace fj::cli
