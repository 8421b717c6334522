// swingfree-server: parses the configuration, opens the database, recovers interrupted jobs,
// starts the workers and serves HTTP until SIGINT or SIGTERM.
#include <httplib.h>
#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "access_log.hpp"
#include "guarded_server.hpp"
#include "swingfree/server/access_policy.hpp"
#include "swingfree/server/diagnosis_jobs.hpp"
#include "swingfree/server/http_api.hpp"
#include "swingfree/server/server_config.hpp"
#include "swingfree/server/session_store.hpp"
#include "swingfree/server/solver_registry.hpp"
#include "swingfree/server/web_root.hpp"

namespace {

// File descriptors kept for the database, the listener and the log beyond the connections.
constexpr std::size_t kSpareFiles = 64;
// Connections the kernel queues while the listener catches up with a burst.
constexpr int kListenBacklog = 1024;

// Raises the open-file limit as far as allowed; returns how many connections it leaves room for.
std::size_t connections_within_file_limit(std::size_t wanted, std::size_t threads) {
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0) return wanted;
  limit.rlim_cur = limit.rlim_max;
  setrlimit(RLIMIT_NOFILE, &limit);
  getrlimit(RLIMIT_NOFILE, &limit);
  const std::size_t reserved = kSpareFiles + 2 * threads;  // a database handle per thread
  const std::size_t room = limit.rlim_cur > reserved ? limit.rlim_cur - reserved : 1;
  if (wanted <= room) return wanted;
  std::fprintf(stderr,
               "swingfree-server: --max-connections %zu lowered to %zu by the open-file limit "
               "(ulimit -n %llu)\n",
               wanted, room, static_cast<unsigned long long>(limit.rlim_cur));
  return room;
}

swingfree::server::ConnectionLimits connection_limits(const swingfree::server::ServerConfig& c) {
  using std::chrono::milliseconds;
  const auto ms = [](double s) { return milliseconds(static_cast<long long>(s * 1000)); };
  swingfree::server::ConnectionLimits limits;
  limits.http_threads = c.http_threads;
  // By default large bodies leave one core to everything else.
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  limits.bulk_threads = c.bulk_threads ? c.bulk_threads : std::max(1u, cores - 1);
  limits.max_connections =
      connections_within_file_limit(c.max_connections, c.http_threads + limits.bulk_threads);
  limits.header_timeout = ms(c.header_timeout_s);
  limits.body_timeout = ms(c.body_timeout_s);
  limits.keep_alive_timeout = ms(c.keep_alive_timeout_s);
  limits.keep_alive_max_requests = c.keep_alive_max_requests;
  limits.write_timeout = ms(c.write_timeout_s);
  limits.framing = {c.max_url_bytes, c.max_header_bytes, c.max_body_bytes};
  limits.max_buffered_body_bytes = c.max_buffered_bytes;
  return limits;
}

int run(const swingfree::server::ServerConfig& config) {
  namespace fs = std::filesystem;
  // Maneuvers by the configured solver, diagnoses (POST /v1/diagnoses) by the same workers.
  swingfree::server::ServiceSolver solver(swingfree::server::make_solver(config.solver));
  const std::size_t workers =
      config.workers ? config.workers : std::max(1u, std::thread::hardware_concurrency());

  const fs::path db_dir = fs::path(config.db_path).parent_path();
  if (!db_dir.empty() && config.db_path != ":memory:") fs::create_directories(db_dir);
  const swingfree::server::ConnectionLimits limits = connection_limits(config);
  const std::size_t http_threads = limits.http_threads + limits.bulk_threads;
  // A file that is not a swingfree database, or a corrupt one, is refused here (exit 2).
  std::unique_ptr<swingfree::storage::ConnectionPool> pool;
  try {
    pool = std::make_unique<swingfree::storage::ConnectionPool>(
        config.db_path, http_threads + workers, swingfree::storage::OpenMode::read_write,
        static_cast<std::int64_t>(config.db_max_bytes));
  } catch (const swingfree::storage::StorageError& e) {
    throw swingfree::server::ConfigError(std::string("--db: ") + e.what());
  }
  swingfree::storage::ManeuverStore store(*pool);
  // The seed is opened read-only and checked (schema version) here, so a bad file fails start-up.
  std::unique_ptr<swingfree::storage::ConnectionPool> seed_pool;
  std::unique_ptr<swingfree::storage::ManeuverStore> seed;
  if (!config.seed_db_path.empty()) {
    try {
      seed_pool = std::make_unique<swingfree::storage::ConnectionPool>(
          config.seed_db_path, http_threads, swingfree::storage::OpenMode::read_only);
    } catch (const swingfree::storage::StorageError& e) {
      throw swingfree::server::ConfigError(std::string("--seed-db: ") + e.what());
    }
    seed = std::make_unique<swingfree::storage::ManeuverStore>(*seed_pool);
  }
  swingfree::server::Metrics metrics;
  swingfree::server::JobService jobs(store, solver, metrics,
                                     {workers, config.queue_limit, config.job_timeout_s});

  swingfree::server::AccessPolicy access;
  if (!config.token_file.empty()) access.tokens = swingfree::server::load_tokens(config.token_file);
  access.protect_reads = config.protect_reads;
  access.cors_origins = config.cors_origins;
  swingfree::server::enable_access_log(config.access_log);

  swingfree::server::GuardedServer http(limits);
  swingfree::server::SessionStore sessions({config.max_sessions, config.session_idle_timeout_s});
  swingfree::server::HttpApi api(store, jobs, solver, metrics, sessions, seed.get());
  api.install(http, config.max_body_bytes);
  swingfree::server::install_access_control(http, access);
  const std::string web_root = swingfree::server::resolve_web_root(config.web_root);
  if (!web_root.empty()) {
    http.set_mount_point("/", web_root);
  } else if (!config.web_root.empty()) {
    std::fprintf(stderr, "swingfree-server: --web-root %s has no index.html\n",
                 config.web_root.c_str());
    return 2;
  }

  const int port = config.port == 0 ? http.bind_to_any_port(config.host)
                                    : (http.bind_to_port(config.host, config.port) ? config.port : -1);
  if (port < 0) {
    std::fprintf(stderr, "swingfree-server: cannot listen on %s:%d\n", config.host.c_str(),
                 config.port);
    return 1;
  }
  http.widen_backlog(kListenBacklog);
  jobs.start();

  // SIGINT/SIGTERM are blocked in every thread (main blocked them before any thread existed);
  // this thread alone receives them and stops the listener.
  std::thread signals([&http] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    int sig = 0;
    sigwait(&set, &sig);
    http.stop();
  });
  signals.detach();

  std::printf("listening on %s:%d (solver %s, %zu workers, db %s%s%s, web %s)\n",
              config.host.c_str(), port, solver.version().c_str(), workers,
              config.db_path.c_str(), seed ? ", seed " : "", config.seed_db_path.c_str(),
              web_root.empty() ? "none" : web_root.c_str());
  std::fflush(stdout);
  const bool ok = http.listen_after_bind();
  http.shut_down();
  jobs.stop();
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string>& names = swingfree::server::solver_names();
  const std::vector<std::string> args(argv + 1, argv + argc);
  std::optional<swingfree::server::ServerConfig> config;
  try {
    config = swingfree::server::parse_server_config(
        args,
        [](const std::string& name) -> std::optional<std::string> {
          const char* v = std::getenv(name.c_str());
          return v ? std::optional<std::string>(v) : std::nullopt;
        },
        names);
  } catch (const swingfree::server::ConfigError& e) {
    std::fprintf(stderr, "swingfree-server: %s\n", e.what());
    return 2;
  }
  if (!config) {
    std::cout << swingfree::server::server_usage(names);
    return 0;
  }

  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  try {
    return run(*config);
  } catch (const swingfree::server::ConfigError& e) {
    std::fprintf(stderr, "swingfree-server: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swingfree-server: %s\n", e.what());
    return 1;
  }
}
