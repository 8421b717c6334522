// The live sessions in memory: bounded in number, each ended after an idle time. Expired sessions
// are dropped whenever the store is used, so no timer thread is needed.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>

#include "swingfree/server/session.hpp"

namespace swingfree::server {

struct SessionLimits {
  std::size_t max_sessions{64};  // --max-sessions
  double idle_timeout_s{600.0};  // --session-idle-timeout
};

// Every session slot is taken; retry_after_s says when the least recently used one expires.
class SessionsFull : public std::runtime_error {
 public:
  SessionsFull(const std::string& message, int retry_after_s)
      : std::runtime_error(message), retry_after_s(retry_after_s) {}
  int retry_after_s;
};

class SessionStore {
 public:
  using Clock = std::chrono::steady_clock;
  explicit SessionStore(SessionLimits limits,
                        std::function<Clock::time_point()> now = [] { return Clock::now(); });

  // A new session under a fresh random id; throws SessionsFull.
  std::shared_ptr<Session> create(const SessionSpec& spec);
  // The session, its idle time restarted; nullptr when unknown or expired.
  std::shared_ptr<Session> find(const std::string& id);
  // False when unknown or expired.
  bool remove(const std::string& id);
  std::size_t active();
  // Prometheus text: active sessions, created, ended by reason.
  std::string render_metrics();

 private:
  struct Entry {
    std::shared_ptr<Session> session;
    Clock::time_point last_used;
  };
  void expire_locked(Clock::time_point now);
  std::string new_id_locked();

  SessionLimits limits_;
  std::function<Clock::time_point()> now_;
  std::mutex mutex_;
  std::map<std::string, Entry> sessions_;
  std::mt19937_64 rng_;
  std::uint64_t created_{0}, deleted_{0}, expired_{0}, refused_{0};
};

}  // namespace swingfree::server
