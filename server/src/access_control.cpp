#include <httplib.h>

#include <algorithm>
#include <fstream>

#include "access_log.hpp"
#include "http_support.hpp"
#include "swingfree/server/access_policy.hpp"
#include "swingfree/server/server_config.hpp"

namespace swingfree::server {

namespace {

using Outcome = httplib::Server::HandlerResponse;

constexpr std::string_view kBearer = "Bearer ";
// Answer headers a browser script may read besides the simple ones.
constexpr const char* kExposedHeaders = "Location, Retry-After, X-Request-Id";
// How long a browser may cache a preflight answer, s.
constexpr const char* kPreflightMaxAge_s = "600";

bool probe(const httplib::Request& req) { return req.path == "/healthz" || req.path == "/readyz"; }

bool needs_token(const AccessPolicy& policy, const httplib::Request& req) {
  if (policy.tokens.empty()) return false;
  const bool read = req.method == "GET" || req.method == "HEAD";
  return !read || (policy.protect_reads && !probe(req));
}

bool has_valid_token(const AccessPolicy& policy, const httplib::Request& req) {
  const std::string header = req.get_header_value("Authorization");
  if (header.compare(0, kBearer.size(), kBearer) != 0) return false;
  const std::string_view sent = std::string_view(header).substr(kBearer.size());
  // Every token is compared, so the time taken does not say which one nearly matched.
  bool match = false;
  for (const std::string& token : policy.tokens) match |= constant_time_equals(sent, token);
  return match;
}

bool origin_allowed(const AccessPolicy& policy, const std::string& origin) {
  return !origin.empty() &&
         std::any_of(policy.cors_origins.begin(), policy.cors_origins.end(),
                     [&](const std::string& o) { return o == "*" || o == origin; });
}

void preflight(const AccessPolicy& policy, const httplib::Request& req, httplib::Response& res) {
  const std::string origin = req.get_header_value("Origin");
  if (!origin.empty() && !origin_allowed(policy, origin)) {
    http::set_error(res, 403, "origin_not_allowed",
                    "origin '" + origin + "' is not among the server's --cors-origin", "Origin");
    return;
  }
  res.status = 204;
  res.set_header("Allow", "GET, POST, DELETE, OPTIONS");
  if (origin.empty()) return;
  res.set_header("Access-Control-Allow-Methods", "GET, POST, DELETE, OPTIONS");
  res.set_header("Access-Control-Allow-Headers", "Authorization, Content-Type, X-Request-Id");
  res.set_header("Access-Control-Max-Age", kPreflightMaxAge_s);
}

}  // namespace

std::vector<std::string> load_tokens(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("--token-file: cannot read '" + path + "'");
  std::vector<std::string> tokens;
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto last = line.find_last_not_of(" \t\r");
    tokens.push_back(line.substr(first, last - first + 1));
  }
  if (tokens.empty()) throw ConfigError("--token-file: '" + path + "' holds no token");
  return tokens;
}

bool constant_time_equals(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0;
    const unsigned char y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0;
    diff |= x ^ y;
  }
  return diff == 0;
}

void install_access_control(httplib::Server& server, const AccessPolicy& policy) {
  server.set_pre_routing_handler([policy](const httplib::Request& req, httplib::Response& res) {
    if (req.method == "OPTIONS") {
      preflight(policy, req, res);
      return Outcome::Handled;
    }
    if (needs_token(policy, req) && !has_valid_token(policy, req)) {
      res.set_header("WWW-Authenticate", "Bearer");
      http::set_error(res, 401, "unauthorized",
                      "this request needs 'Authorization: Bearer <token>' with a token of the "
                      "server's --token-file",
                      "Authorization");
      return Outcome::Handled;
    }
    return Outcome::Unhandled;
  });
  server.set_post_routing_handler([policy](const httplib::Request& req, httplib::Response& res) {
    // The front gave every parsed request an id; one that failed to parse gets its own here.
    const std::string id = req.get_header_value("X-Request-Id");
    res.set_header("X-Request-Id", id.empty() ? new_request_id() : id);
    const std::string origin = req.get_header_value("Origin");
    if (origin_allowed(policy, origin)) {
      res.set_header("Access-Control-Allow-Origin", origin);
      res.set_header("Access-Control-Expose-Headers", kExposedHeaders);
      res.set_header("Vary", "Origin");
    }
  });
}

}  // namespace swingfree::server
