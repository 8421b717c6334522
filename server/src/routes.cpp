#include "swingfree/server/routes.hpp"

namespace swingfree::server {

const std::vector<Route>& routes() {
  static const std::vector<Route> table = {
      {RouteId::submit_maneuver, "POST", "/v1/maneuvers", "/v1/maneuvers"},
      {RouteId::list_maneuvers, "GET", "/v1/maneuvers", "/v1/maneuvers"},
      {RouteId::get_maneuver, "GET", "/v1/maneuvers/{key}", "/v1/maneuvers/([^/]+)"},
      {RouteId::submit_diagnosis, "POST", "/v1/diagnoses", "/v1/diagnoses"},
      {RouteId::get_diagnosis, "GET", "/v1/diagnoses/{key}", "/v1/diagnoses/([^/]+)"},
      {RouteId::get_job, "GET", "/v1/jobs/{id}", "/v1/jobs/([^/]+)"},
      {RouteId::cancel_job, "DELETE", "/v1/jobs/{id}", "/v1/jobs/([^/]+)"},
      {RouteId::simulate, "POST", "/v1/simulate", "/v1/simulate"},
      {RouteId::list_models, "GET", "/v1/models", "/v1/models"},
      {RouteId::healthz, "GET", "/healthz", "/healthz"},
      {RouteId::readyz, "GET", "/readyz", "/readyz"},
      {RouteId::metrics, "GET", "/metrics", "/metrics"},
      {RouteId::openapi, "GET", "/v1/openapi.yaml", "/v1/openapi.yaml"},
      {RouteId::create_session, "POST", "/v1/sessions", "/v1/sessions"},
      {RouteId::get_session, "GET", "/v1/sessions/{id}", "/v1/sessions/([^/]+)"},
      {RouteId::delete_session, "DELETE", "/v1/sessions/{id}", "/v1/sessions/([^/]+)"},
      {RouteId::advance_session, "POST", "/v1/sessions/{id}/advance", "/v1/sessions/([^/]+)/advance"},
      {RouteId::score_session, "POST", "/v1/sessions/{id}/score", "/v1/sessions/([^/]+)/score"},
  };
  return table;
}

}  // namespace swingfree::server
