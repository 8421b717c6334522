// What the route handlers share: the services they answer from, the error a handler throws for a
// 4xx answer, the JSON of a job, the query-parameter readers, and the answer to a submitted
// request (its cached result or its job).
#pragma once

#include <httplib.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "swingfree/server/job_service.hpp"
#include "swingfree/server/maneuver_solver.hpp"
#include "swingfree/server/metrics.hpp"
#include "swingfree/server/session_store.hpp"
#include "swingfree/storage/maneuver_store.hpp"

namespace swingfree::server::http {

inline constexpr const char* kJson = "application/json";

// The services behind the routes.
struct Services {
  storage::ManeuverStore& store;
  JobService& jobs;
  ManeuverSolver& solver;
  Metrics& metrics;
  SessionStore& sessions;
  // The read-only seed database (--seed-db), consulted after store; null without one.
  storage::ManeuverStore* seed{nullptr};
};

using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;

// A 4xx answer raised inside a handler; the exception handler writes it.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, std::string code, const std::string& message, std::string path = "")
      : std::runtime_error(message), status(status), code(std::move(code)), path(std::move(path)) {}
  int status;
  std::string code;
  std::string path;
};

// The error body {"error": {"code", "message", "path"}} with its status.
void set_error(httplib::Response& res, int status, const std::string& code,
               const std::string& message, const std::string& path);

// Unix milliseconds as RFC 3339 UTC, e.g. 2024-05-01T12:00:00.123Z.
std::string rfc3339(std::int64_t unix_ms);

std::string job_url(std::int64_t id);
std::string maneuver_url(const std::string& key);
std::string diagnosis_url(const std::string& key);

nlohmann::json job_json(const storage::JobRecord& job);

// A finite number query parameter within [lo, hi]; fallback when absent.
double number_param(const httplib::Request& req, const char* name, double lo, double hi,
                    double fallback);

// Whether the answer is CSV: ?format=csv|json, else an Accept header naming text/csv.
bool wants_csv(const httplib::Request& req);

// The cached maneuver for key: from the server's own cache, else from the seed database.
std::optional<storage::ManeuverRecord> find_cached(const Services& s, const std::string& key);

// A canonical request: from the cache or the seed (200, body_of the stored record), or its job
// (202 + Location), waiting up to ?wait= seconds for the job to end.
void answer_request(const Services& s, const httplib::Request& req, httplib::Response& res,
                    const nlohmann::json& canonical,
                    std::string (*body_of)(const storage::ManeuverRecord&));

}  // namespace swingfree::server::http
