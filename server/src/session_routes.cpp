// The live sessions: created, advanced by held rates, read back (JSON or run-log CSV), deleted,
// and scored against a target end beside the optimal maneuver for the same task.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "route_handlers.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/api/start_configuration.hpp"
#include "swingfree/server/run_columns.hpp"
#include "swingfree/server/session_score.hpp"
#include "swingfree/server/solver_registry.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::server::http {

using nlohmann::json;

namespace {

[[noreturn]] void out_of_range(const std::string& path, const std::string& message) {
  throw api::InputError(api::error_code::out_of_range, message, path);
}

std::string session_url(const std::string& id) { return "/v1/sessions/" + id; }

json state_json(const Session& session) {
  const Sample s = session.state();
  return {{"t", s.t_s},
          {"slew", rad_to_deg(s.joint[0])},
          {"luff", rad_to_deg(s.joint[1])},
          {"hoist", s.joint[2]},
          {"swing_tangential", rad_to_deg(s.swing_tangential_rad)},
          {"swing_radial", rad_to_deg(s.swing_radial_rad)}};
}

const char* status_of(const Session& session) {
  return session.diverged() ? "diverged" : "running";
}

std::shared_ptr<Session> session_of(const Services& s, const httplib::Request& req) {
  const std::string id = req.matches[1].str();
  auto session = s.sessions.find(id);
  if (!session) throw HttpError(404, "not_found", "no session with id '" + id + "'", "id");
  return session;
}

SessionSpec spec_of(const json& body) {
  const api::JsonObjectReader request(body, "", {"model", "start", "sample_hz"});
  SessionSpec spec;
  const json* model = request.find("model");
  spec.model_json = model ? *model : json("paper-servo");
  spec.model = api::model_from_json(spec.model_json, "model");
  const json* start = request.find("start");
  if (!start) throw api::InputError(api::error_code::missing_field, "missing field 'start'", "start");
  spec.start = api::start_configuration_from_json(*start, "start");
  spec.start_json = *start;
  spec.sample_hz = request.number("sample_hz").value_or(100.0);
  if (!(spec.sample_hz >= 1 && spec.sample_hz <= 1000)) out_of_range("sample_hz", "must be in [1, 1000] Hz");
  return spec;
}

// The rates of one advance in core units, and its length in samples.
struct Advance {
  std::array<double, kAxisCount> rate;
  std::size_t n_samples;
};

Advance advance_of(const json& body, const Session& session) {
  const api::JsonObjectReader request(body, "", {"duration_s", "slew_rate", "luff_rate", "hoist_rate"});
  const double duration_s = request.required_number("duration_s");
  if (!(duration_s > 0 && duration_s <= kMaxAdvance_s)) out_of_range("duration_s", "must be in (0, 1] s");
  const double samples = duration_s * session.sample_hz();
  const double n = std::round(samples);
  if (n < 1 || std::abs(samples - n) > 1e-6 * std::max(1.0, n)) {
    char message[128];
    std::snprintf(message, sizeof message,
                  "must be a whole number of sample intervals (1/%g s)", session.sample_hz());
    out_of_range("duration_s", message);
  }
  if (session.history().size() + static_cast<std::size_t>(n) > kMaxSessionSamples) {
    out_of_range("duration_s", "a session holds at most " + std::to_string(kMaxSessionSamples) +
                                   " samples; start a new one");
  }
  const double slew = request.number("slew_rate").value_or(0.0);
  const double luff = request.number("luff_rate").value_or(0.0);
  const double hoist = request.number("hoist_rate").value_or(0.0);
  if (std::abs(slew) > 360) out_of_range("slew_rate", "must be in [-360, 360] deg/s");
  if (std::abs(luff) > 360) out_of_range("luff_rate", "must be in [-360, 360] deg/s");
  if (std::abs(hoist) > 10) out_of_range("hoist_rate", "must be in [-10, 10] m/s");
  return {{deg_to_rad(slew), deg_to_rad(luff), hoist}, static_cast<std::size_t>(n)};
}

// The optimal maneuver's part of a score: its figures when cached, else its job.
json optimal_part(const Services& s, const Session& session, const json& canonical,
                  const StartConfiguration& end, const ScoreTolerances& tol) {
  const std::string text = canonical.dump();
  const std::string key = maneuver_key(s.solver, text);
  auto cached = s.store.find_maneuver(key);
  s.metrics.count_cache(cached.has_value());
  if (!cached) {
    const storage::JobRecord job = s.jobs.submit(key, text).job;
    if (job.state == storage::JobState::done) cached = s.store.find_maneuver(key);
    if (!cached) {
      return {{"ready", false},
              {"job_url", job_url(job.id)},
              {"job", job_json(job)},
              {"message", "the optimal maneuver is being computed: poll the job, then score again"}};
    }
  }
  const json result = json::parse(cached->result);
  json figures =
      maneuver_figures(session.model(), session.start(), end, result, tol, session.sample_hz());
  figures["ready"] = true;
  figures["maneuver_url"] = maneuver_url(key);
  return figures;
}

}  // namespace

Handler create_session(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const SessionSpec spec = spec_of(api::parse_json_text(req.body));
    std::shared_ptr<Session> session;
    try {
      session = s.sessions.create(spec);
    } catch (const SessionsFull& e) {
      res.set_header("Retry-After", std::to_string(e.retry_after_s));
      set_error(res, 503, "too_many_sessions", e.what(), "");
      return;
    }
    const auto lock = session->lock();
    res.status = 201;
    res.set_header("Location", session_url(session->id()));
    res.set_content(json{{"id", session->id()},
                         {"url", session_url(session->id())},
                         {"sample_hz", session->sample_hz()},
                         {"state", state_json(*session)}}
                        .dump(),
                    kJson);
  };
}

Handler advance_session(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const auto session = session_of(s, req);
    const json body = api::parse_json_text(req.body);
    const auto lock = session->lock();
    const Advance a = advance_of(body, *session);
    const std::size_t first = session->advance(a.rate, a.n_samples);
    const std::span<const Sample> fresh(session->history().begin() + static_cast<std::ptrdiff_t>(first),
                                        session->history().end());
    res.set_content(json{{"status", status_of(*session)},
                         {"state", state_json(*session)},
                         {"samples", fresh.size()},
                         {"run", run_columns_json(fresh)}}
                        .dump(),
                    kJson);
  };
}

Handler get_session(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const bool csv = wants_csv(req);
    const auto session = session_of(s, req);
    const auto lock = session->lock();
    if (csv) {
      std::ostringstream out;
      api::write_run_log_csv(out, session->history());
      res.set_content(out.str(), "text/csv");
      return;
    }
    const auto& spec = session->spec();
    res.set_content(json{{"id", session->id()},
                         {"url", session_url(session->id())},
                         {"model", spec.model_json},
                         {"start", spec.start_json},
                         {"sample_hz", spec.sample_hz},
                         {"status", status_of(*session)},
                         {"state", state_json(*session)},
                         {"samples", session->history().size()},
                         {"run", run_columns_json(session->history())}}
                        .dump(),
                    kJson);
  };
}

Handler delete_session(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const std::string id = req.matches[1].str();
    if (!s.sessions.remove(id)) throw HttpError(404, "not_found", "no session with id '" + id + "'", "id");
    res.status = 204;
  };
}

Handler score_session(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const auto session = session_of(s, req);
    const json body = api::parse_json_text(req.body);
    const api::JsonObjectReader score(body, "", {"end", "objective", "options"});
    const json* end_json = score.find("end");
    if (!end_json) throw api::InputError(api::error_code::missing_field, "missing field 'end'", "end");
    const StartConfiguration end = api::start_configuration_from_json(*end_json, "end");
    // The optimal maneuver is the one POST /v1/maneuvers would give for this start and end.
    json request = {{"start", session->spec().start_json}, {"end", *end_json},
                    {"model", session->spec().model_json}};
    for (const char* key : {"objective", "options"}) {
      if (const json* v = score.find(key)) request[key] = *v;
    }
    const json canonical = s.solver.canonicalize(request);
    const ScoreTolerances tol = score_tolerances(canonical);
    json trainee;
    {
      const auto lock = session->lock();
      trainee = session_figures(*session, end, tol);
    }
    res.set_content(json{{"end", *end_json},
                         {"tolerances",
                          {{"residual_pct", tol.residual_pct},
                           {"position_deg", rad_to_deg(tol.position_rad)},
                           {"cable_m", tol.cable_m}}},
                         {"trainee", trainee},
                         {"optimal", optimal_part(s, *session, canonical, end, tol)}}
                        .dump(),
                    kJson);
  };
}

}  // namespace swingfree::server::http
