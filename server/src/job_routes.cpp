// The jobs: read and cancelled by id.
#include <charconv>

#include "route_handlers.hpp"
#include "swingfree/server/diagnosis_jobs.hpp"

namespace swingfree::server::http {

namespace {

std::int64_t job_id_param(const httplib::Request& req) {
  const std::string& text = req.matches[1].str();
  std::int64_t id = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
  if (ec != std::errc() || end != text.data() + text.size() || id <= 0) {
    throw HttpError(404, "not_found", "no job with id '" + text + "'", "id");
  }
  return id;
}

// A finished maneuver job says whether its plan met the tolerances (the optimizer's
// solver.feasible and solver.violations), so a client polling the job learns it without
// fetching the maneuver.
void add_feasibility(const Services& s, const storage::JobRecord& job, nlohmann::json& out) {
  using nlohmann::json;
  if (job.state != storage::JobState::done || is_diagnosis_request_text(job.request)) return;
  const auto maneuver = s.store.find_maneuver(job.key);
  if (!maneuver) return;
  const json result = json::parse(maneuver->result, nullptr, /*allow_exceptions=*/false);
  const json* solver = result.is_object() && result.contains("solver") ? &result["solver"] : nullptr;
  if (solver == nullptr || !solver->contains("feasible")) return;
  out["feasible"] = (*solver)["feasible"];
  out["violations"] = solver->value("violations", json::array());
}

}  // namespace

Handler get_job(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const std::int64_t id = job_id_param(req);
    const auto job = s.store.find_job(id);
    if (!job) throw HttpError(404, "not_found", "no job with id " + std::to_string(id), "id");
    nlohmann::json out = job_json(*job);
    add_feasibility(s, *job, out);
    res.set_content(out.dump(), kJson);
  };
}

Handler cancel_job(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const std::int64_t id = job_id_param(req);
    const Cancellation c = s.jobs.cancel(id);
    if (!c.job) throw HttpError(404, "not_found", "no job with id " + std::to_string(id), "id");
    if (!c.was_active) {
      throw HttpError(409, "job_finished",
                      "job " + std::to_string(id) + " has already ended (" +
                          storage::job_state_name(c.job->state) + ")",
                      "id");
    }
    res.set_content(job_json(*c.job).dump(), kJson);
  };
}

}  // namespace swingfree::server::http
