// The HTTP/JSON face of the service: installs every route of routes.hpp on a cpp-httplib server
// (the handlers, one source file per resource, are declared in server/src/route_handlers.hpp),
// the error handlers (every error body is {"error": {"code", "message", "path"}}) and the
// request metrics. httplib itself stays out of this header.
#pragma once

#include <cstddef>

#include "swingfree/server/job_service.hpp"
#include "swingfree/server/maneuver_solver.hpp"
#include "swingfree/server/metrics.hpp"
#include "swingfree/server/session_store.hpp"
#include "swingfree/storage/maneuver_store.hpp"

namespace httplib {
class Server;
}

namespace swingfree::server {

// Largest request body accepted by default (a diagnosis carries its run logs); larger ones get
// 413. --max-body-bytes sets it.
inline constexpr std::size_t kMaxBodyBytes = 4 << 20;
// Longest `?wait=` a client may ask a POST /v1/maneuvers to block, s.
inline constexpr double kMaxWait_s = 60.0;

class HttpApi {
 public:
  // seed: a read-only maneuver database consulted after store, before a job is queued; optional.
  HttpApi(storage::ManeuverStore& store, JobService& jobs, ManeuverSolver& solver,
          Metrics& metrics, SessionStore& sessions, storage::ManeuverStore* seed = nullptr)
      : store_(store), jobs_(jobs), solver_(solver), metrics_(metrics), sessions_(sessions),
        seed_(seed) {}

  // Registers the routes, error and exception handlers, the metrics and access-log logger and
  // the body limit on server.
  void install(httplib::Server& server, std::size_t max_body_bytes = kMaxBodyBytes);

 private:
  storage::ManeuverStore& store_;
  JobService& jobs_;
  ManeuverSolver& solver_;
  Metrics& metrics_;
  SessionStore& sessions_;
  storage::ManeuverStore* seed_;
};

}  // namespace swingfree::server
