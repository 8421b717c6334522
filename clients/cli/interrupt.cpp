#include "interrupt.hpp"

#include <atomic>
#include <csignal>

namespace swingfree::cli {

namespace {

std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void raise_interrupt_flag(int) { g_interrupted.store(true); }

using Handler = void (*)(int);
Handler g_previous_int = SIG_DFL;
Handler g_previous_term = SIG_DFL;

}  // namespace

InterruptGuard::InterruptGuard() {
  g_interrupted.store(false);
  g_previous_int = std::signal(SIGINT, raise_interrupt_flag);
  g_previous_term = std::signal(SIGTERM, raise_interrupt_flag);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, g_previous_int);
  std::signal(SIGTERM, g_previous_term);
}

bool interrupted() { return g_interrupted.load(); }

}  // namespace swingfree::cli
