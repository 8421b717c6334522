// The job queue and worker pool. A request missing from the cache becomes one persistent job per
// canonical key (single-flight): concurrent identical requests share it. Jobs wait in a bounded
// FIFO queue for one of N worker threads, each of which runs the solver with a stop callback
// that fires on cancellation, on the per-job time limit, and at shutdown.
//
// Lifecycle (storage/maneuver_store.hpp has the persistent states):
//   submit ──> queued ──worker──> running ──solver returns──> done (maneuver cached, same commit)
//                │                   ├──cancel──────────────> cancelled  (within ~1 s)
//                └──cancel──> cancelled ├──time limit / error───> failed (with the reason)
//                                    └──shutdown or crash──> stays running, requeued by start()
// Invariants:
//  1. A job returned by submit() is committed to storage before submit() returns.
//  2. In memory, a job id is in active_ exactly while the job is queued or running in this
//     process; its key is in active_by_key_ for the same span.
//  3. Only the worker that runs a job moves it out of running; cancel() only asks.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "swingfree/server/maneuver_solver.hpp"
#include "swingfree/server/metrics.hpp"
#include "swingfree/storage/maneuver_store.hpp"

namespace swingfree::server {

struct JobServiceOptions {
  std::size_t workers{1};
  std::size_t queue_limit{64};  // jobs waiting (not running) before submit() refuses new keys
  double job_timeout_s{300.0};  // a running job is failed after this long
};

// The queue holds queue_limit jobs already; the client should retry after retry_after_s.
class QueueFull : public std::runtime_error {
 public:
  explicit QueueFull(int retry_after_s)
      : std::runtime_error("the job queue is full"), retry_after_s_(retry_after_s) {}
  int retry_after_s() const { return retry_after_s_; }

 private:
  int retry_after_s_;
};

// The job a submission leads to: a new one, or the active job for the same key.
struct Submission {
  storage::JobRecord job;
  bool joined{false};
};

// What cancel() found: no such job, a job that had already ended, or one it cancelled.
struct Cancellation {
  std::optional<storage::JobRecord> job;  // the latest record; empty: unknown id
  bool was_active{false};                 // false: the job had already ended before the call
};

class JobService {
 public:
  JobService(storage::ManeuverStore& store, ManeuverSolver& solver, Metrics& metrics,
             JobServiceOptions options);
  JobService(const JobService&) = delete;
  JobService& operator=(const JobService&) = delete;
  ~JobService();

  // Queues again what a previous process left queued or running, then starts the workers.
  void start();
  // Stops the workers. A job still running stays running in storage: the next start() resumes it.
  void stop();
  bool ready() const { return ready_.load(); }

  // For a request whose key is not cached. Throws QueueFull.
  Submission submit(const std::string& key, const std::string& canonical_request);
  // Blocks until the job has ended or timeout passed; the latest record (empty: unknown id).
  std::optional<storage::JobRecord> wait(std::int64_t id, std::chrono::milliseconds timeout);
  // Cancels a queued job at once, or asks a running one to stop and waits for it (up to 2 s).
  Cancellation cancel(std::int64_t id);

  std::size_t queue_depth() const;
  std::size_t running_jobs() const;

 private:
  struct ActiveJob {
    std::string key;
    bool running{false};
    std::atomic<bool> cancel_requested{false};
  };

  void worker_loop();
  void run_job(std::int64_t id, ActiveJob& active);
  // Ends the job's in-memory life and wakes waiters; call with mutex_ held.
  void retire_locked(std::int64_t id);

  storage::ManeuverStore& store_;
  ManeuverSolver& solver_;
  Metrics& metrics_;
  const JobServiceOptions options_;

  mutable std::mutex mutex_;
  std::condition_variable work_available_;
  std::condition_variable job_ended_;
  std::deque<std::int64_t> queue_;
  std::unordered_map<std::int64_t, std::unique_ptr<ActiveJob>> active_;
  std::unordered_map<std::string, std::int64_t> active_by_key_;
  std::size_t running_{0};
  std::atomic<bool> stopping_{false};
  std::atomic<bool> ready_{false};
  std::vector<std::thread> workers_;
};

// Wall-clock time as Unix milliseconds, the storage timestamp unit.
std::int64_t unix_now_ms();

}  // namespace swingfree::server
