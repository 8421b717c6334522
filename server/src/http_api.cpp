#include "swingfree/server/http_api.hpp"

#include <httplib.h>

#include <string>

#include "access_log.hpp"
#include "route_handlers.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/server/routes.hpp"

namespace swingfree::server {

namespace {

using http::Handler;
using http::set_error;

// The route template of the request being served on this thread, for the metrics label. Set by
// the route's handler, read and reset by the logger, which runs on the same thread afterwards.
thread_local const std::string* current_route = nullptr;

Handler handler_for(RouteId id, const http::Services& s) {
  switch (id) {
    case RouteId::submit_maneuver: return http::submit_maneuver(s);
    case RouteId::list_maneuvers: return http::list_maneuvers(s);
    case RouteId::get_maneuver: return http::get_maneuver(s);
    case RouteId::submit_diagnosis: return http::submit_diagnosis(s);
    case RouteId::get_diagnosis: return http::get_diagnosis(s);
    case RouteId::get_job: return http::get_job(s);
    case RouteId::cancel_job: return http::cancel_job(s);
    case RouteId::simulate: return http::simulate();
    case RouteId::list_models: return http::list_models();
    case RouteId::healthz: return http::healthz();
    case RouteId::readyz: return http::readyz(s);
    case RouteId::metrics: return http::metrics(s);
    case RouteId::openapi: return http::openapi();
    case RouteId::create_session: return http::create_session(s);
    case RouteId::get_session: return http::get_session(s);
    case RouteId::delete_session: return http::delete_session(s);
    case RouteId::advance_session: return http::advance_session(s);
    case RouteId::score_session: return http::score_session(s);
  }
  return {};
}

// The one place an exception becomes a response: client errors keep their status, the rest
// is a 500 carrying what() (never a crash, never a dropped connection).
void on_exception(const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
  try {
    std::rethrow_exception(ep);
  } catch (const http::HttpError& e) {
    set_error(res, e.status, e.code, e.what(), e.path);
  } catch (const api::InputError& e) {
    res.status = 400;
    res.set_content(api::error_json(e).dump(), http::kJson);
  } catch (const QueueFull& e) {
    res.set_header("Retry-After", std::to_string(e.retry_after_s()));
    set_error(res, 503, "queue_full", e.what(), "");
  } catch (const storage::StorageFull& e) {
    // Nothing was written; the same request works once the database has room again.
    set_error(res, 507, "storage_full", e.what(), "");
  } catch (const std::exception& e) {
    set_error(res, 500, "internal", e.what(), "");
  } catch (...) {
    set_error(res, 500, "internal", "unknown exception", "");
  }
}

// Errors cpp-httplib produces itself (no route, body too large, malformed request) get the
// same JSON error body; responses that already have one are left alone.
httplib::Server::HandlerWithResponse on_error(std::size_t max_body_bytes) {
  return [max_body_bytes](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    switch (res.status) {
      case 404: set_error(res, 404, "not_found", "no route for " + req.method + " " + req.path,
                          req.path); break;
      case 413: set_error(res, 413, "payload_too_large",
                          "request body exceeds " + std::to_string(max_body_bytes) + " bytes",
                          ""); break;
      default: set_error(res, res.status, "bad_request", "malformed HTTP request", ""); break;
    }
    return httplib::Server::HandlerResponse::Handled;
  };
}

}  // namespace

void HttpApi::install(httplib::Server& server, std::size_t max_body_bytes) {
  const http::Services services{store_, jobs_, solver_, metrics_, sessions_, seed_};
  for (const Route& route : routes()) {
    Handler labelled = [label = &route.path_template, h = handler_for(route.id, services)](
                           const httplib::Request& req, httplib::Response& res) {
      current_route = label;
      h(req, res);
    };
    if (route.method == "GET") server.Get(route.pattern, labelled);
    if (route.method == "POST") server.Post(route.pattern, labelled);
    if (route.method == "DELETE") server.Delete(route.pattern, labelled);
  }

  server.set_payload_max_length(max_body_bytes);
  server.set_exception_handler(on_exception);
  server.set_error_handler(on_error(max_body_bytes));
  server.set_logger([this](const httplib::Request& req, const httplib::Response& res) {
    static const std::string unmatched = "unmatched";
    metrics_.count_request(current_route ? *current_route : unmatched, res.status);
    current_route = nullptr;
    log_access({res.get_header_value("X-Request-Id"), req.remote_addr, req.method, req.path,
                res.status, res.body.size(), ms_since_request_start()});
  });
}

}  // namespace swingfree::server
