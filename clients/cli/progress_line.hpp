// Progress of long-running subcommands on stderr. On a terminal one line is rewritten in place
// (at most ten times a second); otherwise a plain line is printed each time the caller's
// milestone changes (a tenth of the work done, a new job state, five more seconds), so logs stay
// short.
#pragma once

#include <chrono>
#include <string>

namespace swingfree::cli {

class ProgressLine {
 public:
  ProgressLine();

  // Shows text (no newline). On a terminal it replaces the current line unless the last one was
  // shown less than 100 ms ago; otherwise it is printed as a line when milestone differs from
  // the last printed one. `force` shows it regardless (a final state).
  void show(const std::string& text, long milestone, bool force = false);

  // Ends a rewritten line, so that the next message starts on its own line.
  void finish();

  // Seconds since construction.
  double elapsed_s() const;

 private:
  using Clock = std::chrono::steady_clock;
  bool terminal_;
  Clock::time_point start_;
  Clock::time_point last_shown_{};
  long last_milestone_{-1};
  bool open_line_{false};
};

}  // namespace swingfree::cli
