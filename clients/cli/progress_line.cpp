#include "progress_line.hpp"

#include <unistd.h>

#include <cstdio>

namespace swingfree::cli {

ProgressLine::ProgressLine() : terminal_(isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}

void ProgressLine::show(const std::string& text, long milestone, bool force) {
  const Clock::time_point now = Clock::now();
  if (terminal_) {
    if (!force && open_line_ && now - last_shown_ < std::chrono::milliseconds(100)) return;
    std::fprintf(stderr, "\r%s   ", text.c_str());
    open_line_ = true;
  } else {
    if (!force && milestone == last_milestone_) return;
    std::fprintf(stderr, "%s\n", text.c_str());
  }
  std::fflush(stderr);
  last_shown_ = now;
  last_milestone_ = milestone;
}

void ProgressLine::finish() {
  if (terminal_ && open_line_) std::fputc('\n', stderr);
  open_line_ = false;
}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

}  // namespace swingfree::cli
