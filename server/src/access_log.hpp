// Request ids and the access log: one JSON line per answered request on stderr, written whole
// with one write() so lines of concurrent requests never interleave.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace swingfree::server {

// A fresh request id: 16 random hex digits.
std::string new_request_id();

// Whether a client's X-Request-Id is safe to echo and log: 1 to 128 characters of
// [A-Za-z0-9._:-].
bool acceptable_request_id(std::string_view id);

struct AccessRecord {
  std::string request_id;
  std::string remote;  // client address
  std::string method;  // empty when the request was refused before it was parsed
  std::string path;
  int status{0};
  std::size_t response_bytes{0};
  double duration_ms{0};
};

// The record as one JSON object, without the newline.
std::string access_log_line(const AccessRecord& record);

// Writes the record's line to stderr when the log is enabled.
void log_access(const AccessRecord& record);
void enable_access_log(bool on);

// The start of the request being served on this thread, for its duration.
void mark_request_start();
double ms_since_request_start();

}  // namespace swingfree::server
