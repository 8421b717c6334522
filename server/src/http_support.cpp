#include "http_support.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <optional>

#include "swingfree/server/diagnosis_jobs.hpp"
#include "swingfree/server/http_api.hpp"
#include "swingfree/server/solver_registry.hpp"

namespace swingfree::server::http {

using nlohmann::json;
using storage::JobRecord;
using storage::JobState;
using storage::ManeuverRecord;

namespace {

json optional_time(const std::optional<std::int64_t>& unix_ms) {
  return unix_ms ? json(rfc3339(*unix_ms)) : json(nullptr);
}

}  // namespace

void set_error(httplib::Response& res, int status, const std::string& code,
               const std::string& message, const std::string& path) {
  res.status = status;
  res.set_content(json{{"error", {{"code", code}, {"message", message}, {"path", path}}}}.dump(),
                  kJson);
}

std::string rfc3339(std::int64_t unix_ms) {
  const std::time_t s = static_cast<std::time_t>(unix_ms / 1000);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", tm.tm_year + 1900,
                tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<int>(unix_ms % 1000));
  return out;
}

std::string job_url(std::int64_t id) { return "/v1/jobs/" + std::to_string(id); }
std::string maneuver_url(const std::string& key) { return "/v1/maneuvers/" + key; }
std::string diagnosis_url(const std::string& key) { return "/v1/diagnoses/" + key; }

json job_json(const JobRecord& job) {
  json j = {{"id", job.id},
            {"url", job_url(job.id)},
            {"key", job.key},
            {"state", storage::job_state_name(job.state)},
            {"progress", job.progress},
            {"evaluations", job.evaluations},
            {"created_at", rfc3339(job.created_at_ms)},
            {"started_at", optional_time(job.started_at_ms)},
            {"finished_at", optional_time(job.finished_at_ms)}};
  if (job.state == JobState::done) {
    if (is_diagnosis_request_text(job.request)) {
      j["diagnosis_url"] = diagnosis_url(job.key);
    } else {
      j["maneuver_url"] = maneuver_url(job.key);
    }
  }
  if (!job.error.empty()) j["error"] = job.error;
  return j;
}

double number_param(const httplib::Request& req, const char* name, double lo, double hi,
                    double fallback) {
  if (!req.has_param(name)) return fallback;
  const std::string text = req.get_param_value(name);
  std::size_t used = 0;
  double v = NAN;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v >= lo && v <= hi)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    throw HttpError(400, "out_of_range",
                    std::string("query parameter '") + name + "' must be a number in " + range,
                    name);
  }
  return v;
}

bool wants_csv(const httplib::Request& req) {
  if (req.has_param("format")) {
    const std::string format = req.get_param_value("format");
    if (format == "csv") return true;
    if (format == "json") return false;
    throw HttpError(400, "out_of_range", "query parameter 'format' must be \"json\" or \"csv\"",
                    "format");
  }
  return req.get_header_value("Accept").find("text/csv") != std::string::npos;
}

std::optional<ManeuverRecord> find_cached(const Services& s, const std::string& key) {
  if (auto own = s.store.find_maneuver(key)) return own;
  if (s.seed == nullptr) return std::nullopt;
  auto seeded = s.seed->find_maneuver(key);
  if (seeded) s.metrics.count_seed_hit();
  return seeded;
}

void answer_request(const Services& s, const httplib::Request& req, httplib::Response& res,
                    const json& canonical, std::string (*body_of)(const ManeuverRecord&)) {
  const double wait_s = number_param(req, "wait", 0, kMaxWait_s, 0);
  const std::string request_text = canonical.dump();
  const std::string key = maneuver_key(s.solver, request_text);
  if (auto cached = find_cached(s, key)) {
    s.metrics.count_cache(true);
    res.set_content(body_of(*cached), kJson);
    return;
  }
  s.metrics.count_cache(false);
  JobRecord job = s.jobs.submit(key, request_text).job;
  if (wait_s > 0) {
    const auto waited = s.jobs.wait(job.id, std::chrono::milliseconds(std::lround(wait_s * 1e3)));
    if (waited) job = *waited;
    if (job.state == JobState::done) {
      if (auto done = s.store.find_maneuver(key)) {
        res.set_content(body_of(*done), kJson);
        return;
      }
    }
  }
  res.status = 202;
  res.set_header("Location", job_url(job.id));
  res.set_content(job_json(job).dump(), kJson);
}

}  // namespace swingfree::server::http
