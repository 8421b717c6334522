// `swingfree precompute`: computes a grid of maneuvers offline, on N threads, into the database
// that swingfree-server serves from. Resumable: maneuvers already in the database are skipped,
// and each one is committed as soon as it is computed, so Ctrl-C loses nothing finished.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>
#include <unordered_set>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "interrupt.hpp"
#include "progress_line.hpp"
#include "shard.hpp"
#include "subcommands.hpp"
#include "swingfree/api/grid_json.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/server/solver_registry.hpp"
#include "swingfree/storage/connection_pool.hpp"
#include "swingfree/storage/maneuver_store.hpp"

namespace swingfree::cli {

namespace {

using nlohmann::json;

const CommandSpec& precompute_spec() {
  static const CommandSpec spec{
      "precompute",
      "Compute a grid of maneuvers into a maneuver database (the one swingfree-server reads).",
      {
          {"grid", "FILE", "grid JSON: start/end ranges per axis x option sets (docs/cli.md)",
           true},
          {"db", "FILE", "SQLite maneuver database, created if missing", true},
          {"jobs", "N", "worker threads; default: the number of cores"},
          {"solver", "NAME", "the solver, as swingfree-server's --solver; default: its default"},
          {"shard", "I/N",
           "compute only shard I of N (I from 0): the grid split by cache key, so N runs with "
           "I = 0..N-1 cover it exactly once; merge their databases with 'swingfree merge'"},
      },
      "Every request of the grid is validated before anything is computed. Maneuvers already\n"
      "in the database are skipped, so an interrupted run resumes where it stopped; each\n"
      "maneuver is committed when it is done, so Ctrl-C loses only the ones in progress.\n"
      "Progress: a bar with rate and ETA on a terminal, plain lines otherwise.\n"
      "Exit codes: 0 all done, 2 bad grid or options, 1 some maneuvers failed, 130 interrupted.\n\n"
      "Example:\n"
      "  swingfree precompute --grid examples/grid.json --db data/maneuvers.db --jobs 2\n"
      "  swingfree precompute --grid examples/grid.json --db shard-3-of-8.db --shard 3/8\n"};
  return spec;
}

std::int64_t unix_now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct Task {
  std::string key;
  std::string request;  // canonical request text
};

// Progress of the whole run: a bar with rate and ETA, shared by the worker threads.
class GridProgress {
 public:
  explicit GridProgress(std::size_t total) : total_(total) {}

  void update(std::size_t done, std::size_t failed) {
    std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t finished = done + failed;
    const double elapsed_s = line_.elapsed_s();
    const double rate = elapsed_s > 0 ? static_cast<double>(finished) / elapsed_s : 0.0;
    const double eta_s = rate > 0 ? static_cast<double>(total_ - finished) / rate : 0.0;
    const double fraction = total_ ? static_cast<double>(finished) / total_ : 1.0;
    constexpr int kWidth = 30;
    const std::string bar = std::string(static_cast<std::size_t>(fraction * kWidth), '#') +
                            std::string(kWidth - static_cast<std::size_t>(fraction * kWidth), '.');
    char text[200];
    std::snprintf(text, sizeof text, "[%s] %zu/%zu %5.1f %%  %.2f/s  ETA %.0f s%s", bar.c_str(),
                  finished, total_, 100 * fraction, rate, eta_s, failed ? "  (failures)" : "");
    // Without a terminal: a line every 5 s and at the end.
    line_.show(text, static_cast<long>(elapsed_s / 5.0), finished == total_);
  }
  void finish() { line_.finish(); }

 private:
  std::size_t total_;
  ProgressLine line_;
  std::mutex mutex_;
};

// --jobs: the number of worker threads; default the number of cores.
std::size_t jobs_option(const ParsedArgs& args) {
  std::size_t jobs = std::max(1u, std::thread::hardware_concurrency());
  if (auto text = args.get("jobs")) {
    const double n = parse_number(*text, "--jobs");
    if (n < 1 || n > 256 || n != static_cast<double>(static_cast<int>(n))) {
      throw api::InputError(api::error_code::invalid_option, "must be a whole number in [1, 256]",
                            "--jobs");
    }
    jobs = static_cast<std::size_t>(n);
  }
  return jobs;
}

// Every request of the grid, expanded, validated and canonicalized, with its cache key, before
// anything is computed.
std::vector<Task> grid_tasks(const std::string& grid_file, const server::ManeuverSolver& solver) {
  const std::vector<json> requests = with_source(grid_file, [&] {
    return api::expand_grid(api::parse_json_text(read_text_file(grid_file, "--grid")));
  });
  std::vector<Task> tasks;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const std::string request_text =
        with_source(grid_file + ": request " + std::to_string(i + 1) + " " + requests[i].dump(),
                    [&] { return solver.canonicalize(requests[i]).dump(); });
    tasks.push_back({server::maneuver_key(solver, request_text), request_text});
  }
  return tasks;
}

// The shard's tasks whose maneuvers the store lacks, each key once; *present counts the shard's
// keys it has.
std::vector<Task> missing_tasks(std::vector<Task> tasks, const Shard& shard,
                                storage::ManeuverStore& store, std::size_t* present) {
  std::vector<Task> todo;
  std::unordered_set<std::string> seen;  // a grid may spell one request twice
  for (Task& t : tasks) {
    if (shard_of_key(t.key, shard.count) != shard.index) continue;
    if (!seen.insert(t.key).second) continue;
    if (store.find_maneuver(t.key)) {
      ++*present;
    } else {
      todo.push_back(std::move(t));
    }
  }
  return todo;
}

struct GridOutcome {
  std::size_t done{0};
  std::size_t failed{0};
  std::string first_error;  // the first failure's request and message
};

// Solves the tasks on `jobs` threads, committing each maneuver as soon as it is computed; an
// interrupt stops the workers (a stopped solve is not a result).
GridOutcome compute_tasks(const std::vector<Task>& todo, server::ManeuverSolver& solver,
                          storage::ManeuverStore& store, std::size_t jobs) {
  GridProgress progress(todo.size());
  std::atomic<std::size_t> next{0}, done{0}, failed{0};
  std::mutex error_mutex;
  std::string first_error;
  const auto worker = [&] {
    while (!interrupted()) {
      const std::size_t i = next.fetch_add(1);
      if (i >= todo.size()) return;
      try {
        const json result = solver.solve(json::parse(todo[i].request), [](double, std::int64_t) {},
                                         [] { return interrupted(); });
        if (interrupted()) return;  // a stopped solve is not a result
        store.put_maneuver({todo[i].key, todo[i].request, server::cached_result_text(result), unix_now_ms(),
                            solver.version()});
        ++done;
      } catch (const std::exception& e) {
        if (interrupted()) return;
        ++failed;
        std::lock_guard<std::mutex> lock(error_mutex);
        if (first_error.empty()) first_error = todo[i].request + ": " + e.what();
      }
      progress.update(done.load(), failed.load());
    }
  };
  std::vector<std::thread> threads;
  for (std::size_t k = 0; k < std::min(jobs, todo.size()); ++k) threads.emplace_back(worker);
  for (std::thread& t : threads) t.join();
  progress.finish();
  return {done.load(), failed.load(), first_error};
}

}  // namespace

int run_precompute(std::span<const std::string> argv) {
  const ParsedArgs args = parse_args(precompute_spec(), argv);
  if (args.help_requested()) {
    std::cout << help_text(precompute_spec());
    return 0;
  }
  const std::string grid_file = *args.get("grid");
  const std::string solver_name = args.get("solver").value_or(server::solver_names().front());
  const std::size_t jobs = jobs_option(args);
  const Shard shard = args.get("shard") ? parse_shard(*args.get("shard"), "--shard") : Shard{};
  const std::unique_ptr<server::ManeuverSolver> solver = server::make_solver(solver_name);
  if (!solver) {
    throw api::InputError(api::error_code::invalid_option, "unknown solver '" + solver_name + "'",
                          "--solver");
  }
  std::vector<Task> tasks = grid_tasks(grid_file, *solver);
  const std::size_t request_count = tasks.size();

  storage::ConnectionPool pool(*args.get("db"), jobs + 1);
  storage::ManeuverStore store(pool);
  std::size_t present = 0;
  const std::vector<Task> todo = missing_tasks(std::move(tasks), shard, store, &present);
  const std::string scope =
      shard.count == 1 ? "" : " (shard " + std::to_string(shard.index) + "/" +
                                  std::to_string(shard.count) + ": " +
                                  std::to_string(present + todo.size()) + " of them)";
  std::fprintf(stderr,
               "precompute: %zu requests%s, %zu already in %s, %zu to compute on %zu threads\n",
               request_count, scope.c_str(), present, args.get("db")->c_str(), todo.size(), jobs);

  const InterruptGuard interrupt_guard;
  const GridOutcome outcome = compute_tasks(todo, *solver, store, jobs);

  std::fprintf(stderr, "precompute: %zu computed, %zu failed, %zu already present; database has %lld maneuvers\n",
               outcome.done, outcome.failed, present,
               static_cast<long long>(store.count_maneuvers()));
  if (!outcome.first_error.empty()) {
    std::fprintf(stderr, "precompute: first failure: %s\n", outcome.first_error.c_str());
  }
  if (interrupted()) {
    std::fprintf(stderr, "precompute: interrupted; run the same command again to resume\n");
    return kInterruptedExitCode;
  }
  return outcome.failed ? 1 : 0;
}

}  // namespace swingfree::cli
