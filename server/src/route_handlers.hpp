// The handler of every route of routes.hpp, grouped by resource, one source file per group.
#pragma once

#include "http_support.hpp"

namespace swingfree::server::http {

// maneuver_routes.cpp: POST /v1/maneuvers, GET /v1/maneuvers, GET /v1/maneuvers/{key}.
Handler submit_maneuver(const Services& s);
Handler list_maneuvers(const Services& s);
Handler get_maneuver(const Services& s);

// diagnosis_routes.cpp: POST /v1/diagnoses, GET /v1/diagnoses/{key}.
Handler submit_diagnosis(const Services& s);
Handler get_diagnosis(const Services& s);

// job_routes.cpp: GET and DELETE /v1/jobs/{id}.
Handler get_job(const Services& s);
Handler cancel_job(const Services& s);

// simulate_route.cpp: POST /v1/simulate.
Handler simulate();

// session_routes.cpp: POST /v1/sessions, GET and DELETE /v1/sessions/{id},
// POST /v1/sessions/{id}/advance and /score.
Handler create_session(const Services& s);
Handler get_session(const Services& s);
Handler delete_session(const Services& s);
Handler advance_session(const Services& s);
Handler score_session(const Services& s);

// operation_routes.cpp: GET /v1/models, /healthz, /readyz, /metrics, /v1/openapi.yaml.
Handler list_models();
Handler healthz();
Handler readyz(const Services& s);
Handler metrics(const Services& s);
Handler openapi();

}  // namespace swingfree::server::http
