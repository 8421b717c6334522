// swingfree-server: parses the configuration, opens the database, recovers interrupted jobs,
// starts the workers and serves HTTP until SIGINT or SIGTERM.
#include <httplib.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "swingfree/server/diagnosis_jobs.hpp"
#include "swingfree/server/http_api.hpp"
#include "swingfree/server/server_config.hpp"
#include "swingfree/server/session_store.hpp"
#include "swingfree/server/solver_registry.hpp"
#include "swingfree/server/web_root.hpp"

namespace {

// HTTP connections served at once: keep-alive clients each hold a thread (a trainee's live
// session keeps one open), and `?wait=` blocks one.
constexpr std::size_t kHttpThreads = 96;

int run(const swingfree::server::ServerConfig& config) {
  namespace fs = std::filesystem;
  // Maneuvers by the configured solver, diagnoses (POST /v1/diagnoses) by the same workers.
  swingfree::server::ServiceSolver solver(swingfree::server::make_solver(config.solver));
  const std::size_t workers =
      config.workers ? config.workers : std::max(1u, std::thread::hardware_concurrency());

  const fs::path db_dir = fs::path(config.db_path).parent_path();
  if (!db_dir.empty() && config.db_path != ":memory:") fs::create_directories(db_dir);
  swingfree::storage::ConnectionPool pool(config.db_path, kHttpThreads + workers);
  swingfree::storage::ManeuverStore store(pool);
  // The seed is opened read-only and checked (schema version) here, so a bad file fails start-up.
  std::unique_ptr<swingfree::storage::ConnectionPool> seed_pool;
  std::unique_ptr<swingfree::storage::ManeuverStore> seed;
  if (!config.seed_db_path.empty()) {
    try {
      seed_pool = std::make_unique<swingfree::storage::ConnectionPool>(
          config.seed_db_path, kHttpThreads, swingfree::storage::OpenMode::read_only);
    } catch (const swingfree::storage::StorageError& e) {
      throw swingfree::server::ConfigError(std::string("--seed-db: ") + e.what());
    }
    seed = std::make_unique<swingfree::storage::ManeuverStore>(*seed_pool);
  }
  swingfree::server::Metrics metrics;
  swingfree::server::JobService jobs(store, solver, metrics,
                                     {workers, config.queue_limit, config.job_timeout_s});

  httplib::Server http;
  http.new_task_queue = [] { return new httplib::ThreadPool(kHttpThreads); };
  http.set_keep_alive_max_count(10000);
  // Without TCP_NODELAY, Nagle's algorithm and delayed ACKs add ~40 ms to small responses.
  http.set_tcp_nodelay(true);
  swingfree::server::SessionStore sessions({config.max_sessions, config.session_idle_timeout_s});
  swingfree::server::HttpApi api(store, jobs, solver, metrics, sessions, seed.get());
  api.install(http);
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
