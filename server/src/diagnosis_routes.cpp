// The diagnoses: submitted (cached report or job) and read back.
#include "route_handlers.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/server/diagnosis_jobs.hpp"

namespace swingfree::server::http {

using nlohmann::json;
using storage::ManeuverRecord;

namespace {

// A diagnosis result: the report, without the (large) runs it was computed from.
std::string diagnosis_body(const ManeuverRecord& m) {
  return "{\"key\":" + json(m.key).dump() + ",\"url\":" + json(diagnosis_url(m.key)).dump() +
         ",\"version\":" + json(m.solver_version).dump() + ",\"created_at\":\"" +
         rfc3339(m.created_at_ms) + "\",\"report\":" + m.result + "}";
}

}  // namespace

Handler submit_diagnosis(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    answer_request(s, req, res, canonical_diagnosis_request(api::parse_json_text(req.body)),
                   diagnosis_body);
  };
}

Handler get_diagnosis(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const std::string key = req.matches[1].str();
    const auto m = s.store.find_maneuver(key);
    if (!m || m->solver_version != kDiagnosisVersion) {
      throw HttpError(404, "not_found", "no diagnosis with key '" + key + "'", "key");
    }
    res.set_content(diagnosis_body(*m), kJson);
  };
}

}  // namespace swingfree::server::http
