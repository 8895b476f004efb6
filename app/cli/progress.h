// A one-line progress display for long commands: "[ 12/331] Hand_0000002.jpg" rewritten in place
// on a terminal, nothing at all when stderr is not a terminal (logs, pipes, tests).
#pragma once

#include <unistd.h>

#include <ostream>
#include <string>

namespace fj::cli {

class TerminalProgress {
 public:
  explicit TerminalProgress(std::ostream& err, bool enabled = ::isatty(STDERR_FILENO) != 0)
      : err_(err), enabled_(enabled) {}
  ~TerminalProgress() { finish(); }

  void update(int done, int total, const std::string& label) {
    if (!enabled_) return;
    std::string line = "[" + std::to_string(done) + "/" + std::to_string(total) + "] " + label;
    if (line.size() > 78) line = line.substr(0, 75) + "...";
    err_ << "\r" << line << std::string(width_ > line.size() ? width_ - line.size() : 0, ' ')
         << std::flush;
    width_ = line.size();
    shown_ = true;
  }
  // Clears the line so that the next message starts at column 0.
  void finish() {
    if (!shown_) return;
    err_ << "\r" << std::string(width_, ' ') << "\r" << std::flush;
    shown_ = false;
  }

 private:
  std::ostream& err_;
  bool enabled_;
  bool shown_ = false;
  std::size_t width_ = 0;
};

}  // namespace fj::cli
