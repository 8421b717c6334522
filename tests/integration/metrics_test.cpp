#include "swingfree/server/metrics.hpp"

#include <gtest/gtest.h>

namespace swingfree::server {
namespace {

bool has_line(const std::string& text, const std::string& line) {
  return text.find("\n" + line + "\n") != std::string::npos || text.rfind(line + "\n", 0) == 0;
}

TEST(Metrics, CountsRequestsByRouteAndStatus) {
  Metrics m;
  m.count_request("/v1/jobs/{id}", 200);
  m.count_request("/v1/jobs/{id}", 200);
  m.count_request("/v1/jobs/{id}", 404);
  const std::string text = m.render(0, 0);
  EXPECT_TRUE(has_line(text, "swingfree_http_requests_total{route=\"/v1/jobs/{id}\",status=\"200\"} 2"));
  EXPECT_TRUE(has_line(text, "swingfree_http_requests_total{route=\"/v1/jobs/{id}\",status=\"404\"} 1"));
  EXPECT_TRUE(has_line(text, "# TYPE swingfree_http_requests_total counter"));
}

TEST(Metrics, GaugesAndCacheCounters) {
  Metrics m;
  m.count_cache(true);
  m.count_cache(true);
  m.count_cache(false);
  const std::string text = m.render(7, 2);
  EXPECT_TRUE(has_line(text, "swingfree_cache_hits_total 2"));
  EXPECT_TRUE(has_line(text, "swingfree_cache_misses_total 1"));
  EXPECT_TRUE(has_line(text, "swingfree_queue_depth 7"));
  EXPECT_TRUE(has_line(text, "swingfree_jobs_running 2"));
}

TEST(Metrics, JobDurationHistogramIsCumulative) {
  Metrics m;
  m.observe_job(0.05, storage::JobState::done);    // <= 0.1
  m.observe_job(0.3, storage::JobState::done);     // <= 0.5
  m.observe_job(1000, storage::JobState::failed);  // only +Inf
  const std::string text = m.render(0, 0);
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_bucket{le=\"0.1\"} 1"));
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_bucket{le=\"0.25\"} 1"));
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_bucket{le=\"0.5\"} 2"));
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_bucket{le=\"300\"} 2"));
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_bucket{le=\"+Inf\"} 3"));
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_count 3"));
  EXPECT_TRUE(has_line(text, "swingfree_job_duration_seconds_sum 1000.35"));
  EXPECT_TRUE(has_line(text, "swingfree_jobs_finished_total{state=\"done\"} 2"));
  EXPECT_TRUE(has_line(text, "swingfree_jobs_finished_total{state=\"failed\"} 1"));
}

}  // namespace
}  // namespace swingfree::server
