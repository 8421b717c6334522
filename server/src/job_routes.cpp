// The jobs: read and cancelled by id.
#include <charconv>

#include "route_handlers.hpp"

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

}  // namespace

Handler get_job(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const std::int64_t id = job_id_param(req);
    const auto job = s.store.find_job(id);
    if (!job) throw HttpError(404, "not_found", "no job with id " + std::to_string(id), "id");
    res.set_content(job_json(*job).dump(), kJson);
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
