#include "access_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "http_support.hpp"

namespace swingfree::server {

namespace {

std::atomic<bool> log_enabled{true};
thread_local std::chrono::steady_clock::time_point request_start = std::chrono::steady_clock::now();

constexpr std::size_t kMaxRequestIdBytes = 128;

}  // namespace

std::string new_request_id() {
  thread_local std::mt19937_64 engine{std::random_device{}()};
  static constexpr char kHex[] = "0123456789abcdef";
  std::uint64_t bits = engine();
  std::string id(16, '0');
  for (char& c : id) {
    c = kHex[bits & 0xf];
    bits >>= 4;
  }
  return id;
}

bool acceptable_request_id(std::string_view id) {
  return !id.empty() && id.size() <= kMaxRequestIdBytes &&
         std::all_of(id.begin(), id.end(), [](char c) {
           return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                  c == ':' || c == '-';
         });
}

std::string access_log_line(const AccessRecord& r) {
  const auto now = std::chrono::system_clock::now();
  const auto unix_ms =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count();
  // Paths come from clients: dump() escapes them, and replaces invalid UTF-8 rather than throw.
  const nlohmann::json line = {{"time", http::rfc3339(unix_ms)},
                               {"request_id", r.request_id},
                               {"remote", r.remote},
                               {"method", r.method},
                               {"path", r.path},
                               {"status", r.status},
                               {"bytes", r.response_bytes},
                               {"duration_ms", std::round(r.duration_ms * 1000) / 1000}};
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

void log_access(const AccessRecord& record) {
  if (!log_enabled.load(std::memory_order_relaxed)) return;
  const std::string line = access_log_line(record) + "\n";
  // One write per line: stderr is unbuffered, and writes this small are not split.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, line.data(), line.size());
}

void enable_access_log(bool on) { log_enabled.store(on, std::memory_order_relaxed); }

void mark_request_start() { request_start = std::chrono::steady_clock::now(); }

double ms_since_request_start() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                   request_start)
      .count();
}

}  // namespace swingfree::server
