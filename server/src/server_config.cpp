#include "swingfree/server/server_config.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace swingfree::server {

namespace {

// How to store one option's text into the config.
struct OptionSpec {
  const char* flag;
  const char* env;
  std::function<void(ServerConfig&, const std::string& value, const std::string& source)> set;
};

long long parse_integer(const std::string& value, const std::string& source, long long lo,
                        long long hi) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
  if (ec != std::errc() || end != value.data() + value.size() || v < lo || v > hi) {
    throw ConfigError(source + ": '" + value + "' is not an integer in [" + std::to_string(lo) +
                      ", " + std::to_string(hi) + "]");
  }
  return v;
}

double parse_seconds(const std::string& value, const std::string& source) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != value.size() || !std::isfinite(v) || v <= 0) {
    throw ConfigError(source + ": '" + value + "' is not a positive number of seconds");
  }
  return v;
}

// Setters of a count within [lo, hi] and of a positive number of seconds.
auto count_into(std::size_t ServerConfig::*field, long long lo, long long hi) {
  return [field, lo, hi](ServerConfig& c, const std::string& v, const std::string& source) {
    c.*field = static_cast<std::size_t>(parse_integer(v, source, lo, hi));
  };
}
auto seconds_into(double ServerConfig::*field) {
  return [field](ServerConfig& c, const std::string& v, const std::string& source) {
    c.*field = parse_seconds(v, source);
  };
}

std::vector<OptionSpec> option_specs(const std::vector<std::string>& solver_names) {
  return {
      {"--host", "SWINGFREE_HOST",
       [](ServerConfig& c, const std::string& v, const std::string& source) {
         if (v.empty()) throw ConfigError(source + ": the host must not be empty");
         c.host = v;
       }},
      {"--port", "SWINGFREE_PORT",
       [](ServerConfig& c, const std::string& v, const std::string& source) {
         c.port = static_cast<int>(parse_integer(v, source, 0, 65535));
       }},
      {"--db", "SWINGFREE_DB",
       [](ServerConfig& c, const std::string& v, const std::string& source) {
         if (v.empty()) throw ConfigError(source + ": the database path must not be empty");
         c.db_path = v;
       }},
      {"--workers", "SWINGFREE_WORKERS", count_into(&ServerConfig::workers, 1, 256)},
      {"--queue-limit", "SWINGFREE_QUEUE_LIMIT", count_into(&ServerConfig::queue_limit, 0, 1000000)},
      {"--job-timeout", "SWINGFREE_JOB_TIMEOUT", seconds_into(&ServerConfig::job_timeout_s)},
      {"--solver", "SWINGFREE_SOLVER",
       [solver_names](ServerConfig& c, const std::string& v, const std::string& source) {
         if (std::find(solver_names.begin(), solver_names.end(), v) == solver_names.end()) {
           std::string known;
           for (const auto& n : solver_names) known += (known.empty() ? "" : ", ") + n;
           throw ConfigError(source + ": unknown solver '" + v + "' (known: " + known + ")");
         }
         c.solver = v;
       }},
      {"--max-sessions", "SWINGFREE_MAX_SESSIONS", count_into(&ServerConfig::max_sessions, 1, 10000)},
      {"--session-idle-timeout", "SWINGFREE_SESSION_IDLE_TIMEOUT",
       seconds_into(&ServerConfig::session_idle_timeout_s)},
      {"--web-root", "SWINGFREE_WEB_ROOT",
       [](ServerConfig& c, const std::string& v, const std::string& source) {
         if (v.empty()) throw ConfigError(source + ": the web root must not be empty");
         c.web_root = v;
       }},
      {"--seed-db", "SWINGFREE_SEED_DB",
       [](ServerConfig& c, const std::string& v, const std::string&) { c.seed_db_path = v; }},
  };
}

}  // namespace

std::optional<ServerConfig> parse_server_config(const std::vector<std::string>& args,
                                                const EnvLookup& env,
                                                const std::vector<std::string>& solver_names) {
  ServerConfig config;
  if (!solver_names.empty()) config.solver = solver_names.front();
  const std::vector<OptionSpec> specs = option_specs(solver_names);
  for (const OptionSpec& spec : specs) {
    if (const auto value = env(spec.env)) spec.set(config, *value, spec.env);
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--help" || arg == "-h") return std::nullopt;
    const std::size_t eq = arg.find('=');
    const std::string flag = arg.substr(0, eq);
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const OptionSpec& s) { return flag == s.flag; });
    if (spec == specs.end()) throw ConfigError("unknown option '" + arg + "' (see --help)");
    std::string value;
    if (eq != std::string::npos) {
      value = arg.substr(eq + 1);
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      throw ConfigError(flag + ": missing value");
    }
    spec->set(config, value, flag);
  }
  return config;
}

std::string server_usage(const std::vector<std::string>& solver_names) {
  std::string solvers;
  for (const auto& n : solver_names) solvers += (solvers.empty() ? "" : "|") + n;
  return "usage: swingfree-server [options]\n"
         "\n"
         "Serves swing-free maneuvers over HTTP/JSON, computing misses on a worker pool and\n"
         "caching them in SQLite.\n"
         "\n"
         "options (each also from the environment variable in brackets):\n"
         "  --host HOST        address to listen on, default 127.0.0.1 [SWINGFREE_HOST]\n"
         "  --port N           TCP port, 0 = any free port, default 8080 [SWINGFREE_PORT]\n"
         "  --db PATH          SQLite database, default data/swingfree.db [SWINGFREE_DB]\n"
         "  --workers N        solver threads, default the core count [SWINGFREE_WORKERS]\n"
         "  --queue-limit N    queued jobs before new ones get 503, default 64\n"
         "                     [SWINGFREE_QUEUE_LIMIT]\n"
         "  --job-timeout S    seconds a job may run before it fails, default 300\n"
         "                     [SWINGFREE_JOB_TIMEOUT]\n"
         "  --solver NAME      " + solvers + ", default " +
         (solver_names.empty() ? std::string() : solver_names.front()) +
         " [SWINGFREE_SOLVER]\n"
         "  --max-sessions N   live sessions at once before new ones get 503, default 64\n"
         "                     [SWINGFREE_MAX_SESSIONS]\n"
         "  --session-idle-timeout S\n"
         "                     seconds a live session may stay unused, default 600\n"
         "                     [SWINGFREE_SESSION_IDLE_TIMEOUT]\n"
         "  --web-root DIR     the web frontend served at /, default the installed one\n"
         "                     [SWINGFREE_WEB_ROOT]\n"
         "  --seed-db PATH     read-only maneuver database (e.g. a merged precompute) consulted\n"
         "                     after --db and before queuing a job; never written, so replicas\n"
         "                     may share it [SWINGFREE_SEED_DB]\n"
         "  --help             this text\n"
         "\n"
         "On start it prints 'listening on HOST:PORT' to stdout once it accepts connections.\n";
}

}  // namespace swingfree::server
