// Service metrics in the Prometheus text exposition format (version 0.0.4): requests by route and
// status, cache hits and misses, queue depth, running jobs and a job duration histogram.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "swingfree/storage/maneuver_store.hpp"

namespace swingfree::server {

class Metrics {
 public:
  // Upper bounds of the job duration histogram buckets, s (plus +Inf).
  static constexpr std::array<double, 11> kJobDurationBuckets_s = {
      0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 120, 300};

  // route is the route's template (`/v1/jobs/{id}`), so label cardinality stays bounded.
  void count_request(const std::string& route, int status);
  void count_cache(bool hit);
  // A submission (also a cache hit) or read by key answered from the seed database (--seed-db).
  void count_seed_hit();
  // A job that ended (done, failed or cancelled) after running for seconds.
  void observe_job(double seconds, storage::JobState outcome);

  // The exposition; queue depth and running jobs are gauges sampled by the caller.
  std::string render(std::size_t queue_depth, std::size_t running_jobs) const;

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, int>, std::uint64_t> requests_;
  std::uint64_t cache_hits_{0}, cache_misses_{0}, seed_hits_{0};
  std::array<std::uint64_t, kJobDurationBuckets_s.size()> job_buckets_{};  // non-cumulative
  std::uint64_t job_count_{0};
  double job_seconds_sum_{0.0};
  std::map<std::string, std::uint64_t> jobs_by_outcome_;
};

}  // namespace swingfree::server
