// Command-line and environment configuration of swingfree-server. Each option may also come from
// an environment variable; the command line wins over the environment, which wins over the
// default.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swingfree::server {

struct ServerConfig {
  std::string host{"127.0.0.1"};          // --host, SWINGFREE_HOST
  int port{8080};                         // --port, SWINGFREE_PORT; 0 = any free port
  std::string db_path{"data/swingfree.db"};  // --db, SWINGFREE_DB
  std::size_t workers{0};                 // --workers, SWINGFREE_WORKERS; 0 = the core count
  std::size_t queue_limit{64};            // --queue-limit, SWINGFREE_QUEUE_LIMIT
  double job_timeout_s{300.0};            // --job-timeout, SWINGFREE_JOB_TIMEOUT
  std::string solver;                     // --solver, SWINGFREE_SOLVER; default: first registered
  std::size_t max_sessions{64};           // --max-sessions, SWINGFREE_MAX_SESSIONS
  double session_idle_timeout_s{600.0};   // --session-idle-timeout, SWINGFREE_SESSION_IDLE_TIMEOUT
  std::string web_root;                   // --web-root, SWINGFREE_WEB_ROOT; empty: the built-in one
  std::string seed_db_path;               // --seed-db, SWINGFREE_SEED_DB; empty = none
  std::size_t db_max_bytes{0};            // --db-max-bytes, SWINGFREE_DB_MAX_BYTES; 0 = no cap

  // HTTP connections and requests (server/src/guarded_server.hpp says how each bound acts).
  std::size_t http_threads{64};           // --http-threads: requests handled at once
  std::size_t bulk_threads{0};            // --bulk-threads: of those with large bodies; 0 = cores - 1
  std::size_t max_connections{4096};      // --max-connections: open at once
  double header_timeout_s{10.0};          // --header-timeout: first byte to end of headers
  double body_timeout_s{30.0};            // --body-timeout: end of headers to end of body
  double write_timeout_s{10.0};           // --write-timeout: a stalled answer ends the connection
  double keep_alive_timeout_s{5.0};       // --keep-alive-timeout: idle time between requests
  std::size_t keep_alive_max_requests{1000};  // --keep-alive-max: requests per connection
  std::size_t max_url_bytes{8192};        // --max-url-bytes: the request line
  std::size_t max_header_bytes{16384};    // --max-header-bytes: request line and headers
  std::size_t max_body_bytes{4 << 20};    // --max-body-bytes
  std::size_t max_buffered_bytes{64 << 20};  // --max-buffered-bytes: bodies held at once

  // Access control and logging.
  std::string token_file;                 // --token-file; empty = no tokens needed
  bool protect_reads{false};              // --protect-reads: GETs need a token too
  std::vector<std::string> cors_origins;  // --cors-origin, repeatable
  bool access_log{true};                  // --access-log on|off: JSON lines on stderr
};

// A bad option or environment value; the message names it and says why.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Looks up an environment variable; empty optional when unset.
using EnvLookup = std::function<std::optional<std::string>(const std::string& name)>;

// args excludes the program name. Returns nullopt when --help was asked for. Throws ConfigError.
std::optional<ServerConfig> parse_server_config(const std::vector<std::string>& args,
                                                const EnvLookup& env,
                                                const std::vector<std::string>& solver_names);

// The --help text.
std::string server_usage(const std::vector<std::string>& solver_names);

}  // namespace swingfree::server
