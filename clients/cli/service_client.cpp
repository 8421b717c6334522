#include "service_client.hpp"

#include <httplib.h>

#include <stdexcept>

#include "swingfree/api/input_error.hpp"

namespace swingfree::cli {

namespace {

ServiceReply to_reply(const httplib::Result& result, const std::string& base_url) {
  if (!result) {
    throw std::runtime_error("cannot reach the service at " + base_url + ": " +
                             httplib::to_string(result.error()));
  }
  ServiceReply reply;
  reply.status = result->status;
  reply.body = result->body;
  reply.location = result->get_header_value("Location");
  const std::string retry = result->get_header_value("Retry-After");
  if (!retry.empty()) reply.retry_after_s = std::atof(retry.c_str());
  return reply;
}

}  // namespace

ServiceClient::ServiceClient(const std::string& base_url, const std::string& option)
    : base_url_(base_url) {
  if (base_url.rfind("http://", 0) != 0) {
    throw api::InputError(api::error_code::invalid_option,
                          "the service URL must start with http://, got '" + base_url + "'",
                          option);
  }
  client_ = std::make_unique<httplib::Client>(base_url);
  client_->set_connection_timeout(5, 0);
  client_->set_read_timeout(120, 0);  // a POST may ask the service to wait for its job
}

ServiceClient::~ServiceClient() = default;

ServiceReply ServiceClient::get(const std::string& path, const std::string& accept) {
  return to_reply(client_->Get(path, httplib::Headers{{"Accept", accept}}), base_url_);
}

ServiceReply ServiceClient::post_json(const std::string& path, const std::string& body) {
  return to_reply(client_->Post(path, body, "application/json"), base_url_);
}

ServiceReply ServiceClient::del(const std::string& path) {
  return to_reply(client_->Delete(path), base_url_);
}

void ServiceClient::expect_success(const ServiceReply& reply, const std::string& what) {
  if (reply.status >= 200 && reply.status < 300) return;
  // The service's errors are {"error": {"code", "message", "path"}}.
  const nlohmann::json body = nlohmann::json::parse(reply.body, nullptr, false);
  const nlohmann::json* error =
      body.is_object() && body.contains("error") ? &body["error"] : nullptr;
  const std::string code = error ? error->value("code", "") : "";
  const std::string message = error ? error->value("message", reply.body) : reply.body;
  const std::string path = error ? error->value("path", "") : "";
  if (reply.status >= 400 && reply.status < 500) {
    throw api::InputError(code.empty() ? "rejected" : code,
                          what + ": the service answered " + std::to_string(reply.status) + ": " +
                              message,
                          path);
  }
  throw std::runtime_error(what + ": the service answered " + std::to_string(reply.status) +
                           ": " + message);
}

nlohmann::json ServiceClient::expect_json(const ServiceReply& reply, const std::string& what) {
  expect_success(reply, what);
  nlohmann::json body = nlohmann::json::parse(reply.body, nullptr, false);
  if (body.is_discarded()) throw std::runtime_error(what + ": the service sent invalid JSON");
  return body;
}

}  // namespace swingfree::cli
