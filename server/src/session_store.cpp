#include "swingfree/server/session_store.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>

namespace swingfree::server {

SessionStore::SessionStore(SessionLimits limits, std::function<Clock::time_point()> now)
    : limits_(limits), now_(std::move(now)) {
  std::random_device device;
  std::seed_seq seed{device(), device(), device(), device()};
  rng_.seed(seed);
}

// 128 random bits as hex: ids cannot be guessed from one another.
std::string SessionStore::new_id_locked() {
  char id[33];
  const auto hi = static_cast<unsigned long long>(rng_());
  const auto lo = static_cast<unsigned long long>(rng_());
  std::snprintf(id, sizeof id, "%016llx%016llx", hi, lo);
  return id;
}

void SessionStore::expire_locked(Clock::time_point now) {
  const auto idle = std::chrono::duration<double>(limits_.idle_timeout_s);
  for (auto it = sessions_.begin(); it != sessions_.end();) {
    if (now - it->second.last_used >= idle) {
      it = sessions_.erase(it);
      ++expired_;
    } else {
      ++it;
    }
  }
}

std::shared_ptr<Session> SessionStore::create(const SessionSpec& spec) {
  const auto now = now_();
  std::lock_guard lock(mutex_);
  expire_locked(now);
  if (sessions_.size() >= limits_.max_sessions) {
    ++refused_;
    auto oldest = now;
    for (const auto& [id, e] : sessions_) oldest = std::min(oldest, e.last_used);
    const double left_s =
        limits_.idle_timeout_s - std::chrono::duration<double>(now - oldest).count();
    throw SessionsFull("all " + std::to_string(limits_.max_sessions) + " sessions are in use",
                       std::max(1, static_cast<int>(std::ceil(left_s))));
  }
  std::string id = new_id_locked();
  auto session = std::make_shared<Session>(id, spec);
  sessions_.emplace(std::move(id), Entry{session, now});
  ++created_;
  return session;
}

std::shared_ptr<Session> SessionStore::find(const std::string& id) {
  const auto now = now_();
  std::lock_guard lock(mutex_);
  expire_locked(now);
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return nullptr;
  it->second.last_used = now;
  return it->second.session;
}

bool SessionStore::remove(const std::string& id) {
  const auto now = now_();
  std::lock_guard lock(mutex_);
  expire_locked(now);
  if (sessions_.erase(id) == 0) return false;
  ++deleted_;
  return true;
}

std::size_t SessionStore::active() {
  const auto now = now_();
  std::lock_guard lock(mutex_);
  expire_locked(now);
  return sessions_.size();
}

std::string SessionStore::render_metrics() {
  const auto now = now_();
  std::lock_guard lock(mutex_);
  expire_locked(now);
  std::ostringstream out;
  const auto family = [&out](const char* name, const char* type, const char* help) {
    out << "# HELP " << name << " " << help << "\n# TYPE " << name << " " << type << "\n";
  };
  family("swingfree_sessions_active", "gauge", "Live sessions in memory.");
  out << "swingfree_sessions_active " << sessions_.size() << "\n";
  family("swingfree_sessions_created_total", "counter", "Live sessions created.");
  out << "swingfree_sessions_created_total " << created_ << "\n";
  family("swingfree_sessions_refused_total", "counter",
         "Session creations refused: all slots in use.");
  out << "swingfree_sessions_refused_total " << refused_ << "\n";
  family("swingfree_sessions_ended_total", "counter", "Live sessions ended, by reason.");
  out << "swingfree_sessions_ended_total{reason=\"deleted\"} " << deleted_ << "\n"
      << "swingfree_sessions_ended_total{reason=\"idle\"} " << expired_ << "\n";
  return out.str();
}

}  // namespace swingfree::server
