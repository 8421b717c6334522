// Ctrl-C for long-running subcommands: while an InterruptGuard lives, SIGINT and SIGTERM only
// raise a flag that the work polls, so it can stop cleanly (no partial output, nothing committed
// half). The shell's exit code for such a stop is kInterruptedExitCode.
#pragma once

namespace swingfree::cli {

// 128 + SIGINT, the shell convention.
inline constexpr int kInterruptedExitCode = 130;

class InterruptGuard {
 public:
  InterruptGuard();   // clears the flag and installs the handlers
  ~InterruptGuard();  // restores the previous handlers
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// True once SIGINT or SIGTERM arrived under the current guard.
bool interrupted();

}  // namespace swingfree::cli
