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
