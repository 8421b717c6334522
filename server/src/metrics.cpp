#include "swingfree/server/metrics.hpp"

#include <sstream>

namespace swingfree::server {

void Metrics::count_request(const std::string& route, int status) {
  std::lock_guard lock(mutex_);
  ++requests_[{route, status}];
}

void Metrics::count_cache(bool hit) {
  std::lock_guard lock(mutex_);
  ++(hit ? cache_hits_ : cache_misses_);
}

void Metrics::count_seed_hit() {
  std::lock_guard lock(mutex_);
  ++seed_hits_;
}

void Metrics::observe_job(double seconds, storage::JobState outcome) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < kJobDurationBuckets_s.size(); ++i) {
    if (seconds <= kJobDurationBuckets_s[i]) {
      ++job_buckets_[i];
      break;
    }
  }
  ++job_count_;
  job_seconds_sum_ += seconds;
  ++jobs_by_outcome_[storage::job_state_name(outcome)];
}

std::string Metrics::render(std::size_t queue_depth, std::size_t running_jobs) const {
  std::lock_guard lock(mutex_);
  std::ostringstream out;
  out << "# HELP swingfree_http_requests_total HTTP requests by route template and status.\n"
         "# TYPE swingfree_http_requests_total counter\n";
  for (const auto& [labels, n] : requests_) {
    out << "swingfree_http_requests_total{route=\"" << labels.first << "\",status=\""
        << labels.second << "\"} " << n << "\n";
  }
  out << "# HELP swingfree_cache_hits_total Maneuver requests answered from the cache.\n"
         "# TYPE swingfree_cache_hits_total counter\n"
      << "swingfree_cache_hits_total " << cache_hits_ << "\n"
      << "# HELP swingfree_cache_misses_total Maneuver requests that needed a job.\n"
         "# TYPE swingfree_cache_misses_total counter\n"
      << "swingfree_cache_misses_total " << cache_misses_ << "\n"
      << "# HELP swingfree_seed_hits_total Submissions and reads by key answered from the seed database.\n"
         "# TYPE swingfree_seed_hits_total counter\n"
      << "swingfree_seed_hits_total " << seed_hits_ << "\n"
      << "# HELP swingfree_queue_depth Jobs waiting for a worker.\n"
         "# TYPE swingfree_queue_depth gauge\n"
      << "swingfree_queue_depth " << queue_depth << "\n"
      << "# HELP swingfree_jobs_running Jobs being computed.\n"
         "# TYPE swingfree_jobs_running gauge\n"
      << "swingfree_jobs_running " << running_jobs << "\n"
      << "# HELP swingfree_jobs_finished_total Jobs that ended, by final state.\n"
         "# TYPE swingfree_jobs_finished_total counter\n";
  for (const auto& [state, n] : jobs_by_outcome_) {
    out << "swingfree_jobs_finished_total{state=\"" << state << "\"} " << n << "\n";
  }
  out << "# HELP swingfree_job_duration_seconds Run time of jobs that ended.\n"
         "# TYPE swingfree_job_duration_seconds histogram\n";
  std::uint64_t cumulative = 0;
  for (std::size_t i = 0; i < kJobDurationBuckets_s.size(); ++i) {
    cumulative += job_buckets_[i];
    out << "swingfree_job_duration_seconds_bucket{le=\"" << kJobDurationBuckets_s[i] << "\"} "
        << cumulative << "\n";
  }
  out << "swingfree_job_duration_seconds_bucket{le=\"+Inf\"} " << job_count_ << "\n"
      << "swingfree_job_duration_seconds_sum " << job_seconds_sum_ << "\n"
      << "swingfree_job_duration_seconds_count " << job_count_ << "\n";
  return out.str();
}

}  // namespace swingfree::server
