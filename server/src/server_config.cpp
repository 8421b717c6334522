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
  // A switch takes no value on the command line (`--protect-reads` means on).
  bool is_switch{false};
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

bool parse_switch(const std::string& value, const std::string& source) {
  if (value == "1" || value == "on" || value == "true" || value == "yes") return true;
  if (value == "0" || value == "off" || value == "false" || value == "no") return false;
  throw ConfigError(source + ": '" + value + "' is not on or off");
}

// Setters of a count within [lo, hi], of a positive number of seconds and of on/off.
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
auto switch_into(bool ServerConfig::*field) {
  return [field](ServerConfig& c, const std::string& v, const std::string& source) {
    c.*field = parse_switch(v, source);
  };
}

// Origins as a browser sends them: scheme, host and optional port, no path; or "*".
void add_origins(ServerConfig& c, const std::string& list, const std::string& source) {
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string origin = list.substr(start, comma - start);
    const std::size_t scheme = origin.find("://");
    const bool web = (origin.rfind("http://", 0) == 0 || origin.rfind("https://", 0) == 0) &&
                     origin.size() > scheme + 3 &&
                     origin.find('/', scheme + 3) == std::string::npos;
    if (origin != "*" && !web) {
      throw ConfigError(source + ": '" + origin +
                        "' is not an origin like https://host[:port] or *");
    }
    c.cors_origins.push_back(origin);
    start = comma + 1;
  }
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
      {"--db-max-bytes", "SWINGFREE_DB_MAX_BYTES",
       count_into(&ServerConfig::db_max_bytes, 0, 1LL << 50)},
      {"--http-threads", "SWINGFREE_HTTP_THREADS", count_into(&ServerConfig::http_threads, 1, 1024)},
      {"--bulk-threads", "SWINGFREE_BULK_THREADS", count_into(&ServerConfig::bulk_threads, 1, 1024)},
      {"--max-connections", "SWINGFREE_MAX_CONNECTIONS",
       count_into(&ServerConfig::max_connections, 1, 1000000)},
      {"--header-timeout", "SWINGFREE_HEADER_TIMEOUT", seconds_into(&ServerConfig::header_timeout_s)},
      {"--body-timeout", "SWINGFREE_BODY_TIMEOUT", seconds_into(&ServerConfig::body_timeout_s)},
      {"--write-timeout", "SWINGFREE_WRITE_TIMEOUT", seconds_into(&ServerConfig::write_timeout_s)},
      {"--keep-alive-timeout", "SWINGFREE_KEEP_ALIVE_TIMEOUT",
       seconds_into(&ServerConfig::keep_alive_timeout_s)},
      {"--keep-alive-max", "SWINGFREE_KEEP_ALIVE_MAX",
       count_into(&ServerConfig::keep_alive_max_requests, 1, 1000000)},
      // cpp-httplib itself refuses request lines over 8192 bytes.
      {"--max-url-bytes", "SWINGFREE_MAX_URL_BYTES", count_into(&ServerConfig::max_url_bytes, 256, 8192)},
      {"--max-header-bytes", "SWINGFREE_MAX_HEADER_BYTES",
       count_into(&ServerConfig::max_header_bytes, 1024, 1 << 20)},
      {"--max-body-bytes", "SWINGFREE_MAX_BODY_BYTES",
       count_into(&ServerConfig::max_body_bytes, 1024, 1LL << 30)},
      {"--max-buffered-bytes", "SWINGFREE_MAX_BUFFERED_BYTES",
       count_into(&ServerConfig::max_buffered_bytes, 1024, 1LL << 34)},
      {"--token-file", "SWINGFREE_TOKEN_FILE",
       [](ServerConfig& c, const std::string& v, const std::string& source) {
         if (v.empty()) throw ConfigError(source + ": the token file path must not be empty");
         c.token_file = v;
       }},
      {"--protect-reads", "SWINGFREE_PROTECT_READS", switch_into(&ServerConfig::protect_reads),
       true},
      {"--cors-origin", "SWINGFREE_CORS_ORIGINS", add_origins},
      {"--access-log", "SWINGFREE_ACCESS_LOG", switch_into(&ServerConfig::access_log)},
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
    } else if (spec->is_switch) {
      value = "on";
    } else if (i + 1 < args.size()) {
      value = args[++i];
    } else {
      throw ConfigError(flag + ": missing value");
    }
    spec->set(config, value, flag);
  }
  // The bounds nest: the request line is part of the headers, a body fits in the buffer.
  if (config.max_url_bytes > config.max_header_bytes) {
    throw ConfigError("--max-url-bytes " + std::to_string(config.max_url_bytes) +
                      " exceeds --max-header-bytes " + std::to_string(config.max_header_bytes));
  }
  if (config.max_body_bytes > config.max_buffered_bytes) {
    throw ConfigError("--max-body-bytes " + std::to_string(config.max_body_bytes) +
                      " exceeds --max-buffered-bytes " + std::to_string(config.max_buffered_bytes));
  }
  if (config.protect_reads && config.token_file.empty()) {
    throw ConfigError("--protect-reads needs --token-file");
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
         "  --db-max-bytes N   largest size of the --db file; a job whose result does not fit\n"
         "                     fails, submissions get 507 until there is room; 0 = no cap\n"
         "                     (default) [SWINGFREE_DB_MAX_BYTES]\n"
         "\n"
         "HTTP connections and requests (a bound crossed is refused with a JSON error):\n"
         "  --http-threads N   requests handled at once, default 64 [SWINGFREE_HTTP_THREADS]\n"
         "  --bulk-threads N   requests with bodies over 64 KiB handled at once (besides the\n"
         "                     --http-threads), default the core count - 1, at least 1\n"
         "                     [SWINGFREE_BULK_THREADS]\n"
         "  --max-connections N\n"
         "                     connections open at once, then 503, default 4096\n"
         "                     [SWINGFREE_MAX_CONNECTIONS]\n"
         "  --header-timeout S seconds from a request's first byte to the end of its headers,\n"
         "                     then 408, default 10 [SWINGFREE_HEADER_TIMEOUT]\n"
         "  --body-timeout S   seconds from the headers to the end of the body, then 408,\n"
         "                     default 30 [SWINGFREE_BODY_TIMEOUT]\n"
         "  --write-timeout S  seconds an answer may wait for the client to read, default 10\n"
         "                     [SWINGFREE_WRITE_TIMEOUT]\n"
         "  --keep-alive-timeout S\n"
         "                     seconds an idle connection stays open, default 5\n"
         "                     [SWINGFREE_KEEP_ALIVE_TIMEOUT]\n"
         "  --keep-alive-max N requests per connection, default 1000 [SWINGFREE_KEEP_ALIVE_MAX]\n"
         "  --max-url-bytes N  longest request line (method, URL, version), then 414,\n"
         "                     default and most 8192 [SWINGFREE_MAX_URL_BYTES]\n"
         "  --max-header-bytes N\n"
         "                     longest request line and headers, then 431, default 16384\n"
         "                     [SWINGFREE_MAX_HEADER_BYTES]\n"
         "  --max-body-bytes N largest request body, then 413, default 4194304\n"
         "                     [SWINGFREE_MAX_BODY_BYTES]\n"
         "  --max-buffered-bytes N\n"
         "                     request bodies held in memory at once (later ones wait),\n"
         "                     default 67108864 [SWINGFREE_MAX_BUFFERED_BYTES]\n"
         "\n"
         "Access control and logging:\n"
         "  --token-file PATH  bearer tokens, one per line: POST and DELETE then need\n"
         "                     'Authorization: Bearer TOKEN', else 401 [SWINGFREE_TOKEN_FILE]\n"
         "  --protect-reads    GET needs a token too (not /healthz, /readyz)\n"
         "                     [SWINGFREE_PROTECT_READS=on|off]\n"
         "  --cors-origin ORIGIN\n"
         "                     a browser origin allowed to call the API, e.g.\n"
         "                     https://training.example, or *; repeatable\n"
         "                     [SWINGFREE_CORS_ORIGINS, comma-separated]\n"
         "  --access-log on|off\n"
         "                     one JSON line per request on stderr, default on\n"
         "                     [SWINGFREE_ACCESS_LOG]\n"
         "\n"
         "\n"
         "  --help             this text\n"
         "\n"
         "On start it prints 'listening on HOST:PORT' to stdout once it accepts connections.\n";
}

}  // namespace swingfree::server
