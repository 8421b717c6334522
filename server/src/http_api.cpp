#include "swingfree/server/http_api.hpp"

#include <httplib.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/server/commands_csv.hpp"
#include "swingfree/server/diagnosis_jobs.hpp"
#include "swingfree/server/openapi_document.hpp"
#include "swingfree/server/routes.hpp"
#include "swingfree/server/solver_registry.hpp"
#include "swingfree/server/simulate_endpoint.hpp"

namespace swingfree::server {

namespace {

using nlohmann::json;
using storage::JobRecord;
using storage::JobState;
using storage::ManeuverRecord;

constexpr const char* kJson = "application/json";

// A 4xx answer raised inside a handler; the exception handler writes it.
class HttpError : public std::runtime_error {
 public:
  HttpError(int status, std::string code, const std::string& message, std::string path = "")
      : std::runtime_error(message), status(status), code(std::move(code)), path(std::move(path)) {}
  int status;
  std::string code;
  std::string path;
};

// The route template of the request being served on this thread, for the metrics label. Set by
// the route's handler, read and reset by the logger, which runs on the same thread afterwards.
thread_local const std::string* current_route = nullptr;

void set_error(httplib::Response& res, int status, const std::string& code,
               const std::string& message, const std::string& path) {
  res.status = status;
  res.set_content(json{{"error", {{"code", code}, {"message", message}, {"path", path}}}}.dump(),
                  kJson);
}

// Unix milliseconds as RFC 3339 UTC, e.g. 2024-05-01T12:00:00.123Z.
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

json optional_time(const std::optional<std::int64_t>& unix_ms) {
  return unix_ms ? json(rfc3339(*unix_ms)) : json(nullptr);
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

// The stored JSON texts are spliced in as they are: a cache hit parses nothing.
std::string maneuver_body(const ManeuverRecord& m) {
  std::string body = "{\"key\":" + json(m.key).dump() + ",\"url\":" +
                     json(maneuver_url(m.key)).dump() + ",\"solver_version\":" +
                     json(m.solver_version).dump() + ",\"created_at\":\"" +
                     rfc3339(m.created_at_ms) + "\",\"request\":";
  body.reserve(body.size() + m.request.size() + m.result.size() + 16);
  body += m.request;
  body += ",\"result\":";
  body += m.result;
  body += "}";
  return body;
}

// A diagnosis result: the report, without the (large) runs it was computed from.
std::string diagnosis_body(const ManeuverRecord& m) {
  return "{\"key\":" + json(m.key).dump() + ",\"url\":" + json(diagnosis_url(m.key)).dump() +
         ",\"version\":" + json(m.solver_version).dump() + ",\"created_at\":\"" +
         rfc3339(m.created_at_ms) + "\",\"report\":" + m.result + "}";
}

std::int64_t job_id_param(const httplib::Request& req) {
  const std::string& text = req.matches[1].str();
  std::int64_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id <= 0) {
    throw HttpError(404, "not_found", "no job with id '" + text + "'", "id");
  }
  return id;
}

// A finite number query parameter within [lo, hi]; fallback when absent.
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

}  // namespace

void HttpApi::install(httplib::Server& server) {
  using Handler = std::function<void(const httplib::Request&, httplib::Response&)>;

  // A canonical request: from the cache (200), or its job (202 + Location), waiting up to
  // ?wait= seconds for the job to end.
  const auto answer_request = [this](const httplib::Request& req, httplib::Response& res,
                                     const json& canonical,
                                     std::string (*body_of)(const ManeuverRecord&)) {
    const double wait_s = number_param(req, "wait", 0, kMaxWait_s, 0);
    const std::string request_text = canonical.dump();
    const std::string key = maneuver_key(solver_, request_text);
    if (auto cached = store_.find_maneuver(key)) {
      metrics_.count_cache(true);
      res.set_content(body_of(*cached), kJson);
      return;
    }
    metrics_.count_cache(false);
    JobRecord job = jobs_.submit(key, request_text).job;
    if (wait_s > 0) {
      const auto waited = jobs_.wait(job.id, std::chrono::milliseconds(std::lround(wait_s * 1e3)));
      if (waited) job = *waited;
      if (job.state == JobState::done) {
        if (auto done = store_.find_maneuver(key)) {
          res.set_content(body_of(*done), kJson);
          return;
        }
      }
    }
    res.status = 202;
    res.set_header("Location", job_url(job.id));
    res.set_content(job_json(job).dump(), kJson);
  };

  const auto submit = [this, answer_request](const httplib::Request& req, httplib::Response& res) {
    answer_request(req, res, solver_.canonicalize(api::parse_json_text(req.body)), maneuver_body);
  };

  const auto submit_diagnosis = [answer_request](const httplib::Request& req,
                                                 httplib::Response& res) {
    answer_request(req, res, canonical_diagnosis_request(api::parse_json_text(req.body)),
                   diagnosis_body);
  };

  const auto get_diagnosis = [this](const httplib::Request& req, httplib::Response& res) {
    const std::string key = req.matches[1].str();
    const auto m = store_.find_maneuver(key);
    if (!m || m->solver_version != kDiagnosisVersion) {
      throw HttpError(404, "not_found", "no diagnosis with key '" + key + "'", "key");
    }
    res.set_content(diagnosis_body(*m), kJson);
  };

  const auto list_maneuvers = [this](const httplib::Request& req, httplib::Response& res) {
    const auto limit = static_cast<std::size_t>(number_param(req, "limit", 1, 1000, 100));
    const std::string cursor = req.has_param("cursor") ? req.get_param_value("cursor") : "";
    const auto rows = store_.list_maneuvers(limit, cursor);
    json items = json::array();
    for (const auto& r : rows) {
      if (r.solver_version == kDiagnosisVersion) continue;  // a diagnosis, not a maneuver
      items.push_back({{"key", r.key},
                       {"url", maneuver_url(r.key)},
                       {"solver_version", r.solver_version},
                       {"created_at", rfc3339(r.created_at_ms)}});
    }
    const json next = rows.size() == limit ? json(rows.back().key) : json(nullptr);
    res.set_content(json{{"maneuvers", items}, {"next_cursor", next}}.dump(), kJson);
  };

  const auto get_maneuver = [this](const httplib::Request& req, httplib::Response& res) {
    const std::string key = req.matches[1].str();
    const bool csv = wants_csv(req);
    const auto m = store_.find_maneuver(key);
    if (!m || m->solver_version == kDiagnosisVersion) {
      throw HttpError(404, "not_found", "no maneuver with key '" + key + "'", "key");
    }
    if (csv) {
      res.set_content(commands_csv(json::parse(m->result)), "text/csv");
    } else {
      res.set_content(maneuver_body(*m), kJson);
    }
  };

  const auto get_job = [this](const httplib::Request& req, httplib::Response& res) {
    const std::int64_t id = job_id_param(req);
    const auto job = store_.find_job(id);
    if (!job) throw HttpError(404, "not_found", "no job with id " + std::to_string(id), "id");
    res.set_content(job_json(*job).dump(), kJson);
  };

  const auto cancel_job = [this](const httplib::Request& req, httplib::Response& res) {
    const std::int64_t id = job_id_param(req);
    const Cancellation c = jobs_.cancel(id);
    if (!c.job) throw HttpError(404, "not_found", "no job with id " + std::to_string(id), "id");
    if (!c.was_active) {
      throw HttpError(409, "job_finished",
                      "job " + std::to_string(id) + " has already ended (" +
                          storage::job_state_name(c.job->state) + ")",
                      "id");
    }
    res.set_content(job_json(*c.job).dump(), kJson);
  };

  const auto simulate = [](const httplib::Request& req, httplib::Response& res) {
    const bool csv = wants_csv(req);
    const SimulateResponse out = simulate_endpoint(api::parse_json_text(req.body), csv);
    res.set_content(out.body, out.content_type);
  };

  const auto list_models = [](const httplib::Request&, httplib::Response& res) {
    json models = json::array();
    for (const std::string& name : api::preset_names()) {
      models.push_back({{"name", name}, {"model", api::model_to_json(api::preset_model(name))}});
    }
    res.set_content(json{{"models", models}}.dump(), kJson);
  };

  const auto healthz = [](const httplib::Request&, httplib::Response& res) {
    res.set_content("{\"status\":\"ok\"}", kJson);
  };

  const auto readyz = [this](const httplib::Request&, httplib::Response& res) {
    // Ready once the workers run and the database answers.
    store_.count_jobs(JobState::queued);
    if (!jobs_.ready()) throw HttpError(503, "not_ready", "the job service is not running");
    res.set_content("{\"status\":\"ready\"}", kJson);
  };

  const auto metrics = [this](const httplib::Request&, httplib::Response& res) {
    res.set_content(metrics_.render(jobs_.queue_depth(), jobs_.running_jobs()),
                    "text/plain; version=0.0.4");
  };

  const auto openapi = [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(openapi_yaml()), "application/yaml");
  };

  for (const Route& route : routes()) {
    Handler h;
    switch (route.id) {
      case RouteId::submit_maneuver: h = submit; break;
      case RouteId::submit_diagnosis: h = submit_diagnosis; break;
      case RouteId::get_diagnosis: h = get_diagnosis; break;
      case RouteId::list_maneuvers: h = list_maneuvers; break;
      case RouteId::get_maneuver: h = get_maneuver; break;
      case RouteId::get_job: h = get_job; break;
      case RouteId::cancel_job: h = cancel_job; break;
      case RouteId::simulate: h = simulate; break;
      case RouteId::list_models: h = list_models; break;
      case RouteId::healthz: h = healthz; break;
      case RouteId::readyz: h = readyz; break;
      case RouteId::metrics: h = metrics; break;
      case RouteId::openapi: h = openapi; break;
    }
    Handler labelled = [label = &route.path_template, h = std::move(h)](
                           const httplib::Request& req, httplib::Response& res) {
      current_route = label;
      h(req, res);
    };
    if (route.method == "GET") server.Get(route.pattern, labelled);
    if (route.method == "POST") server.Post(route.pattern, labelled);
    if (route.method == "DELETE") server.Delete(route.pattern, labelled);
  }

  server.set_payload_max_length(kMaxBodyBytes);

  // The one place an exception becomes a response: client errors keep their status, the rest
  // is a 500 carrying what() (never a crash, never a dropped connection).
  server.set_exception_handler(
      [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        try {
          std::rethrow_exception(ep);
        } catch (const HttpError& e) {
          set_error(res, e.status, e.code, e.what(), e.path);
        } catch (const api::InputError& e) {
          res.status = 400;
          res.set_content(api::error_json(e).dump(), kJson);
        } catch (const QueueFull& e) {
          res.set_header("Retry-After", std::to_string(e.retry_after_s()));
          set_error(res, 503, "queue_full", e.what(), "");
        } catch (const std::exception& e) {
          set_error(res, 500, "internal", e.what(), "");
        } catch (...) {
          set_error(res, 500, "internal", "unknown exception", "");
        }
      });

  // Errors cpp-httplib produces itself (no route, body too large, malformed request) get the
  // same JSON error body; responses that already have one are left alone.
  const httplib::Server::HandlerWithResponse on_error = [](const httplib::Request& req,
                                                            httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    switch (res.status) {
      case 404: set_error(res, 404, "not_found", "no route for " + req.method + " " + req.path,
                          req.path); break;
      case 413: set_error(res, 413, "payload_too_large",
                          "request body exceeds " + std::to_string(kMaxBodyBytes) + " bytes",
                          ""); break;
      default: set_error(res, res.status, "bad_request", "malformed HTTP request", ""); break;
    }
    return httplib::Server::HandlerResponse::Handled;
  };
  server.set_error_handler(on_error);

  server.set_logger([this](const httplib::Request&, const httplib::Response& res) {
    static const std::string unmatched = "unmatched";
    metrics_.count_request(current_route ? *current_route : unmatched, res.status);
    current_route = nullptr;
  });
}

}  // namespace swingfree::server
