#include "swingfree/server/job_service.hpp"
#include "swingfree/server/solver_registry.hpp"

#include <algorithm>
#include <cstdio>

namespace swingfree::server {

using storage::JobRecord;
using storage::JobState;
using Clock = std::chrono::steady_clock;

namespace {

// Progress is persisted at most this often: each write is a durable commit.
constexpr auto kProgressWriteInterval = std::chrono::milliseconds(250);
// How long cancel() waits for a running job's solver to notice the stop request.
constexpr auto kCancelWait = std::chrono::seconds(2);
constexpr int kRetryAfter_s = 5;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::int64_t unix_now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

JobService::JobService(storage::ManeuverStore& store, ManeuverSolver& solver, Metrics& metrics,
                       JobServiceOptions options)
    : store_(store), solver_(solver), metrics_(metrics), options_(options) {}

JobService::~JobService() { stop(); }

void JobService::start() {
  const std::vector<std::int64_t> ids = store_.recover_jobs();
  {
    std::lock_guard lock(mutex_);
    for (const std::int64_t id : ids) {
      const auto job = store_.find_job(id);
      if (!job) continue;
      auto active = std::make_unique<ActiveJob>();
      active->key = job->key;
      active_by_key_[job->key] = id;
      active_.emplace(id, std::move(active));
      // Recovered jobs were acknowledged once: they are queued even beyond the limit.
      queue_.push_back(id);
    }
  }
  const std::size_t n = std::max<std::size_t>(1, options_.workers);
  for (std::size_t i = 0; i < n; ++i) workers_.emplace_back([this] { worker_loop(); });
  ready_ = true;
}

void JobService::stop() {
  ready_ = false;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_available_.notify_all();
  job_ended_.notify_all();
  for (auto& w : workers_) w.join();
  workers_.clear();
}

Submission JobService::submit(const std::string& key, const std::string& canonical_request) {
  std::lock_guard lock(mutex_);
  if (const auto it = active_by_key_.find(key); it != active_by_key_.end()) {
    if (auto job = store_.find_job(it->second)) return {std::move(*job), true};
  }
  if (queue_.size() >= options_.queue_limit) throw QueueFull(kRetryAfter_s);
  storage::JobAdmission admission =
      store_.create_or_find_active_job(key, canonical_request, unix_now_ms());
  const std::int64_t id = admission.job.id;
  if (admission.created) {
    auto active = std::make_unique<ActiveJob>();
    active->key = key;
    active_.emplace(id, std::move(active));
    active_by_key_[key] = id;
    queue_.push_back(id);
    work_available_.notify_one();
  }
  // Not created: another process sharing the database runs that key; report its job.
  return {std::move(admission.job), !admission.created};
}

std::optional<JobRecord> JobService::wait(std::int64_t id, std::chrono::milliseconds timeout) {
  {
    std::unique_lock lock(mutex_);
    job_ended_.wait_for(lock, timeout, [&] { return stopping_ || !active_.count(id); });
  }
  return store_.find_job(id);
}

Cancellation JobService::cancel(std::int64_t id) {
  std::unique_lock lock(mutex_);
  const auto it = active_.find(id);
  if (it == active_.end()) {
    lock.unlock();
    return {store_.find_job(id), false};
  }
  if (!it->second->running) {
    queue_.erase(std::remove(queue_.begin(), queue_.end(), id), queue_.end());
    store_.finish_job(id, JobState::cancelled, "cancelled by client", unix_now_ms());
    retire_locked(id);
  } else {
    it->second->cancel_requested = true;
    job_ended_.wait_for(lock, kCancelWait, [&] { return !active_.count(id); });
  }
  lock.unlock();
  return {store_.find_job(id), true};
}

std::size_t JobService::queue_depth() const {
  std::lock_guard lock(mutex_);
  return queue_.size();
}

std::size_t JobService::running_jobs() const {
  std::lock_guard lock(mutex_);
  return running_;
}

void JobService::retire_locked(std::int64_t id) {
  const auto it = active_.find(id);
  if (it == active_.end()) return;
  active_by_key_.erase(it->second->key);
  active_.erase(it);
  job_ended_.notify_all();
}

void JobService::worker_loop() {
  for (;;) {
    std::int64_t id = 0;
    ActiveJob* active = nullptr;
    {
      std::unique_lock lock(mutex_);
      work_available_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      id = queue_.front();
      queue_.pop_front();
      active = active_.at(id).get();
      active->running = true;
      ++running_;
    }
    try {
      run_job(id, *active);
    } catch (const std::exception& e) {
      // Storage failed under the job (disk full, I/O error). The job fails with the reason when
      // storage still takes that small update; else it stays as storage last recorded it and is
      // retried at the next start. The worker itself carries on.
      std::fprintf(stderr, "swingfree-server: job %lld: %s\n", static_cast<long long>(id),
                   e.what());
      try {
        store_.finish_job(id, JobState::failed,
                          std::string("storage failed: ") + e.what(), unix_now_ms());
        metrics_.observe_job(0, JobState::failed);
      } catch (const std::exception&) {
      }
    }
    std::lock_guard lock(mutex_);
    --running_;
    retire_locked(id);
  }
}

void JobService::run_job(std::int64_t id, ActiveJob& active) {
  const auto job = store_.find_job(id);
  if (!job || job->state != JobState::queued || !store_.start_job(id, unix_now_ms())) return;
  const auto t0 = Clock::now();

  // The key may have been cached between the client's lookup and this job's admission.
  if (auto cached = store_.find_maneuver(job->key)) {
    store_.complete_job(id, *cached, 0, unix_now_ms());
    metrics_.observe_job(seconds_since(t0), JobState::done);
    return;
  }

  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(
               std::chrono::duration<double>(options_.job_timeout_s));
  bool timed_out = false;
  const StopFn should_stop = [&] {
    if (stopping_ || active.cancel_requested) return true;
    if (Clock::now() > deadline) timed_out = true;
    return timed_out;
  };
  std::int64_t evaluations = 0;
  auto last_write = t0;
  const ProgressFn progress = [&](double fraction, std::int64_t evals) {
    evaluations = evals;
    const auto now = Clock::now();
    if (now - last_write < kProgressWriteInterval) return;
    last_write = now;
    store_.update_progress(id, fraction, evals);
  };

  nlohmann::json result;
  std::string error;
  try {
    result = solver_.solve(nlohmann::json::parse(job->request), progress, should_stop);
  } catch (const std::exception& e) {
    error = std::string("solver failed: ") + e.what();
  }

  // Shutting down: leave the job running in storage; the next start() queues it again.
  if (stopping_) return;
  const double run_s = seconds_since(t0);
  const std::int64_t now_ms = unix_now_ms();
  JobState outcome = JobState::failed;
  if (active.cancel_requested) {
    outcome = JobState::cancelled;
    store_.finish_job(id, outcome, "cancelled by client", now_ms);
  } else if (timed_out || Clock::now() > deadline) {
    char reason[96];
    std::snprintf(reason, sizeof reason, "job exceeded its time limit of %g s",
                  options_.job_timeout_s);
    store_.finish_job(id, outcome, reason, now_ms);
  } else if (!error.empty()) {
    store_.finish_job(id, outcome, error, now_ms);
  } else {
    outcome = JobState::done;
    const auto solver_info = result.find("solver");
    if (solver_info != result.end() && solver_info->contains("evaluations")) {
      evaluations = (*solver_info)["evaluations"].get<std::int64_t>();
    }
    const storage::ManeuverRecord maneuver{job->key, job->request, cached_result_text(result), now_ms,
                                           solver_.result_version(nlohmann::json::parse(job->request))};
    store_.complete_job(id, maneuver, evaluations, now_ms);
  }
  metrics_.observe_job(run_s, outcome);
}

}  // namespace swingfree::server
