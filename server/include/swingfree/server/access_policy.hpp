// Who may call the service and from where: bearer tokens for writes (and reads, when asked),
// the origins a browser may call it from (CORS), and the X-Request-Id on every answer.
// httplib stays out of this header.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace httplib {
class Server;
}

namespace swingfree::server {

struct AccessPolicy {
  // Accepted bearer tokens; empty = no token needed.
  std::vector<std::string> tokens;
  // Reads (GET) need a token too; /healthz and /readyz stay open for probes.
  bool protect_reads{false};
  // Origins allowed to call from a browser, e.g. "https://training.example"; "*" = any.
  std::vector<std::string> cors_origins;
};

// The tokens of a token file: one per line, surrounding blanks trimmed, empty lines skipped.
// Throws ConfigError when the file cannot be read or holds no token.
std::vector<std::string> load_tokens(const std::string& path);

// Equal strings, in time independent of where they differ.
bool constant_time_equals(std::string_view a, std::string_view b);

// Installs the token check and CORS preflight (pre-routing) and the X-Request-Id and CORS
// answer headers (post-routing) on server.
void install_access_control(httplib::Server& server, const AccessPolicy& policy);

}  // namespace swingfree::server
