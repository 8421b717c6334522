// POST /v1/simulate: the run log of one bounded simulation, as JSON or CSV.
#include "route_handlers.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/server/simulate_endpoint.hpp"

namespace swingfree::server::http {

Handler simulate() {
  return [](const httplib::Request& req, httplib::Response& res) {
    const bool csv = wants_csv(req);
    const SimulateResponse out = simulate_endpoint(api::parse_json_text(req.body), csv);
    res.set_content(out.body, out.content_type);
  };
}

}  // namespace swingfree::server::http
