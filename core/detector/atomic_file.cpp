#include "detector/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>

#include "detector/errors.h"

namespace fj::core {

namespace {

// Refuses a target that is not a regular file (a folder, a device such as /dev/full, a pipe),
// also when a symbolic link leads to it, rather than replace it by a file. A link to a regular file
// is replaced by the new file itself, as every write-then-rename does: the file it named is left as
// it was (following it would let a link planted in a shared folder redirect the write). Returns
// the mode of the file replaced, if any, for the new one to keep.
std::optional<std::filesystem::perms> checkWriteTarget(const std::filesystem::path& requested) {
  namespace fs = std::filesystem;
  if (requested.empty()) throw Error(ErrorCode::WriteFailed, "output", "no file name given");
  std::error_code ec;
  const fs::file_status st = fs::status(requested, ec);  // through links
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw Error(ErrorCode::WriteFailed, requested.string(),
                fs::is_directory(st) ? "is a folder, not a file"
                                     : "is not a regular file (a device or a pipe): not replaced");
  const fs::file_status own = fs::symlink_status(requested, ec);
  if (fs::is_regular_file(own)) return own.permissions();
  return std::nullopt;
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& requested, std::string_view content) {
  namespace fs = std::filesystem;
  const std::optional<fs::perms> old_mode = checkWriteTarget(requested);
  const fs::path& path = requested;
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  std::string name = ".";
  name.append(path.filename().string()).append(".tmp").append(std::to_string(rd()));
  const fs::path tmp = dir / name;
  auto fail = [&](const std::string& what) {
    const std::string reason = what + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    throw Error(ErrorCode::WriteFailed, requested.string(), reason);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw Error(
        ErrorCode::WriteFailed, requested.string(),
        std::string("cannot create a file in ") + dir.string() + ": " + std::strerror(errno));
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  // The file replaced keeps its permissions (a private 0600 file stays private).
  if (old_mode && ::fchmod(fd, static_cast<mode_t>(*old_mode & fs::perms::mask)) != 0) {
    ::close(fd);
    fail("cannot keep the file's permissions");
  }
  if (::fsync(fd) != 0) {
    ::close(fd);
    fail("fsync failed");
  }
  if (::close(fd) != 0) fail("close failed");
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename failed");
}

std::string readFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw Error(ec ? ErrorCode::FileUnreadable : ErrorCode::FileNotFound, path.string(),
                ec ? ec.message() : std::string("no such file"));  // e.g. "File name too long"
  if (std::filesystem::is_directory(path, ec))
    throw Error(ErrorCode::FileUnreadable, path.string(), "is a folder, not a file");
  // A pipe would block the program until something writes to it, a device such as /dev/zero
  // never ends.
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(ErrorCode::FileUnreadable, path.string(),
                "is not a regular file (a device, a pipe or a socket)");
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{1} << 30;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxBytes)
    throw Error(ErrorCode::FileUnreadable, path.string(),
                "is " + std::to_string(size >> 20) + " MiB, more than the 1024 MiB this reads");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::FileUnreadable, path.string(), "cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error(ErrorCode::FileUnreadable, path.string(), "read failed");
  return ss.str();
}

void checkNestingDepth(std::string_view text, ErrorCode code, const std::string& subject,
                       int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        throw Error(code, subject,
                    "nests deeper than " + std::to_string(max_depth) + " levels of brackets");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void checkIntegerRange(std::string_view text, ErrorCode code, const std::string& subject) {
  auto opens = [](char c) {
    return c == ' ' || c == '\t' || c == ':' || c == ',' || c == '[' || c == '{' || c == '\n' ||
           c == '\r';
  };
  auto closes = [](char c) {
    return c == ' ' || c == '\t' || c == ',' || c == ']' || c == '}' || c == '\n' || c == '\r' ||
           c == '#';
  };
  int line = 1;
  char quote = 0;
  bool comment = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      comment = false;
      if (quote == '\'') quote = 0;  // a single-quoted scalar does not run over lines here
      continue;
    }
    if (comment) continue;
    if (quote) {
      if (c == '\\' && quote == '"')
        ++i;
      else if (c == quote)
        quote = 0;
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
      continue;
    }
    if (c == '#' && (i == 0 || opens(text[i - 1]))) {
      comment = true;
      continue;
    }
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+')) continue;
    if (i > 0 && !opens(text[i - 1])) continue;
    std::size_t j = i + ((c == '-' || c == '+') ? 1 : 0);
    const std::size_t digits = j;
    while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) ++j;
    if (j == digits || (j < text.size() && !closes(text[j]))) {
      i = j - 1;  // past the token (j > i: it starts with a digit or a sign)
      continue;
    }
    const std::string_view token = text.substr(i, j - i);
    const std::string_view magnitude = text.substr(digits, j - digits);
    const std::size_t lead = std::min(magnitude.find_first_not_of('0'), magnitude.size());
    const std::string_view significant = magnitude.substr(lead);
    const std::string_view limit = c == '-' ? "2147483648" : "2147483647";
    if (significant.size() > limit.size() ||
        (significant.size() == limit.size() && significant > limit))
      throw Error(code, subject,
                  "line " + std::to_string(line) + ": the integer " + std::string(token) +
                      " does not fit in 32 bits (it would be read wrapped)");
    i = j - 1;
  }
}

std::string preparedYaml(std::string text, ErrorCode code, const std::string& subject) {
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  int line = 1;
  bool indent = true;
  for (const char c : text) {
    if (c == '\n') {
      ++line;
      indent = true;
    } else if (indent && c == '\t') {
      throw Error(
          code, subject,
          "line " + std::to_string(line) + ": a tab in the indentation (YAML indents with spaces)");
    } else if (c != ' ') {
      indent = false;
    }
  }
  checkNestingDepth(text, code, subject);
  checkIntegerRange(text, code, subject);
  return text;
}

}  // namespace fj::core
