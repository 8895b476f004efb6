// Write-then-rename file output for files users care about (labels, sessions, calibrations,
// reports): a crash or a full disk never leaves a half-written file in place of the old one.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "detector/errors.h"

namespace fj::core {

// Writes `content` to a temporary file beside `path`, flushes it to disk and renames it over
// `path`, keeping the replaced file's permissions. A path that names (or links to) a folder, a
// device or a pipe is refused; a symbolic link to a file is replaced by the new file, the file it
// named left as it was. Throws Error(WriteFailed) naming the path when any step fails; the old file
// is then untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view content);

// Reads a whole regular file of at most 1 GiB (a pipe or a device is refused: it could block or
// never end). Throws Error(FileNotFound / FileUnreadable) naming the path.
std::string readFile(const std::filesystem::path& path);

// Refuses text whose brackets ([ and {) nest deeper than `max_depth` outside double-quoted strings,
// with Error(code) naming `subject`: the YAML and JSON readers recurse once per level and a crafted
// file of a few hundred kilobytes would overflow the stack.
void checkNestingDepth(std::string_view text, ErrorCode code, const std::string& subject,
                       int max_depth = 100);

// Refuses an integer literal (plain digits with an optional sign, outside quotes and comments)
// beyond the 32 bits OpenCV's YAML and JSON readers keep, with Error(code) naming `subject`, the
// line and the number: they wrap it silently (an image width of 4294968320 reads as 1024).
void checkIntegerRange(std::string_view text, ErrorCode code, const std::string& subject);

// YAML text ready for OpenCV's reader: a UTF-8 byte-order mark removed, a tab in a line's
// indentation refused with its line number (YAML indents with spaces; OpenCV's own message does
// not say where), brackets checked as checkNestingDepth does, integers as checkIntegerRange does.
std::string preparedYaml(std::string text, ErrorCode code, const std::string& subject);

}  // namespace fj::core
