// Write-then-rename file output for files users care about (labels, sessions, calibrations,
// reports): a crash or a full disk never leaves a half-written file in place of the old one.
#pragma once

#include <filesystem>
#include <string_view>

namespace fj::core {

// Writes `content` to a temporary file beside `path`, flushes it to disk and renames it over
// `path`. A symbolic link is followed (the file it names is replaced, the link stays); a path that
// names a folder, a device or a pipe is refused. Throws Error(WriteFailed) naming the path when any
// step fails; the old file is then untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole regular file of at most 1 GiB (a pipe or a device is refused: it could block or
// never end). Throws Error(FileNotFound / FileUnreadable) naming the path.
std::string readFile(const std::filesystem::path& path);

}  // namespace fj::core
