// The HTTP routes of swingfree-server, as data: method, the OpenAPI path template and the
// cpp-httplib pattern. The table drives handler registration, the route label of each request's
// metrics, and the test that keeps api/openapi.yaml true.
#pragma once

#include <string>
#include <vector>

namespace swingfree::server {

enum class RouteId {
  submit_maneuver,
  list_maneuvers,
  get_maneuver,
  submit_diagnosis,
  get_diagnosis,
  get_job,
  cancel_job,
  simulate,
  list_models,
  healthz,
  readyz,
  metrics,
  openapi,
  create_session,
  get_session,
  delete_session,
  advance_session,
  score_session,
};

struct Route {
  RouteId id;
  std::string method;         // GET, POST, DELETE
  std::string path_template;  // as in api/openapi.yaml: /v1/jobs/{id}
  std::string pattern;        // cpp-httplib regex: /v1/jobs/([^/]+)
};

const std::vector<Route>& routes();

}  // namespace swingfree::server
