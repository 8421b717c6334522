// The service itself: the model presets, liveness and readiness, the metrics, the OpenAPI text.
#include "route_handlers.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/server/openapi_document.hpp"

namespace swingfree::server::http {

using nlohmann::json;

Handler list_models() {
  return [](const httplib::Request&, httplib::Response& res) {
    json models = json::array();
    for (const std::string& name : api::preset_names()) {
      models.push_back({{"name", name}, {"model", api::model_to_json(api::preset_model(name))}});
    }
    res.set_content(json{{"models", models}}.dump(), kJson);
  };
}

Handler healthz() {
  return [](const httplib::Request&, httplib::Response& res) {
    res.set_content("{\"status\":\"ok\"}", kJson);
  };
}

Handler readyz(const Services& s) {
  return [s](const httplib::Request&, httplib::Response& res) {
    // Ready once the workers run and the database answers.
    s.store.count_jobs(storage::JobState::queued);
    if (!s.jobs.ready()) throw HttpError(503, "not_ready", "the job service is not running");
    res.set_content("{\"status\":\"ready\"}", kJson);
  };
}

Handler metrics(const Services& s) {
  return [s](const httplib::Request&, httplib::Response& res) {
    res.set_content(s.metrics.render(s.jobs.queue_depth(), s.jobs.running_jobs()) +
                        s.sessions.render_metrics(),
                    "text/plain; version=0.0.4");
  };
}

Handler openapi() {
  return [](const httplib::Request&, httplib::Response& res) {
    res.set_content(std::string(openapi_yaml()), "application/yaml");
  };
}

}  // namespace swingfree::server::http
