// The maneuvers: submitted (cached result or job), listed by key, read as JSON or command CSV.
#include <cstddef>

#include "route_handlers.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/server/commands_csv.hpp"
#include "swingfree/server/diagnosis_jobs.hpp"

namespace swingfree::server::http {

using nlohmann::json;
using storage::ManeuverRecord;

namespace {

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

}  // namespace

Handler submit_maneuver(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    answer_request(s, req, res, s.solver.canonicalize(api::parse_json_text(req.body)),
                   maneuver_body);
  };
}

Handler list_maneuvers(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const auto limit = static_cast<std::size_t>(number_param(req, "limit", 1, 1000, 100));
    const std::string cursor = req.has_param("cursor") ? req.get_param_value("cursor") : "";
    // Diagnoses share the results table; the query leaves them out, so that a page is full
    // whenever a next one exists. One row beyond the page says whether it does.
    auto rows = s.store.list_maneuvers(limit + 1, cursor, kDiagnosisVersion);
    const bool more = rows.size() > limit;
    if (more) rows.pop_back();
    json items = json::array();
    for (const auto& r : rows) {
      items.push_back({{"key", r.key},
                       {"url", maneuver_url(r.key)},
                       {"solver_version", r.solver_version},
                       {"created_at", rfc3339(r.created_at_ms)}});
    }
    const json next = more ? json(rows.back().key) : json(nullptr);
    res.set_content(json{{"maneuvers", items}, {"next_cursor", next}}.dump(), kJson);
  };
}

Handler get_maneuver(const Services& s) {
  return [s](const httplib::Request& req, httplib::Response& res) {
    const std::string key = req.matches[1].str();
    const bool csv = wants_csv(req);
    const auto m = find_cached(s, key);
    if (!m || m->solver_version == kDiagnosisVersion) {
      throw HttpError(404, "not_found", "no maneuver with key '" + key + "'", "key");
    }
    if (csv) {
      res.set_content(commands_csv(json::parse(m->result)), "text/csv");
    } else {
      res.set_content(maneuver_body(*m), kJson);
    }
  };
}

}  // namespace swingfree::server::http
