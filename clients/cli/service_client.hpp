// A small client of the maneuver service's HTTP API (docs/service.md), shared by the remote
// subcommands. Connection failures and 5xx answers are internal errors (exit 1); a 4xx answer is
// the user's input error and becomes api::InputError with the service's own code, message and
// path (exit 2).
#pragma once

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace httplib {
class Client;
}

namespace swingfree::cli {

struct ServiceReply {
  int status{0};
  std::string body;
  std::string location;        // the Location header, if any
  double retry_after_s{0.0};   // the Retry-After header of a 503, if any
};

class ServiceClient {
 public:
  // base_url like http://127.0.0.1:8080; `option` names where it came from, for errors.
  ServiceClient(const std::string& base_url, const std::string& option);
  ~ServiceClient();

  ServiceReply get(const std::string& path, const std::string& accept = "application/json");
  ServiceReply post_json(const std::string& path, const std::string& body);
  ServiceReply del(const std::string& path);

  // The reply's JSON body, after turning an error status into the matching exception.
  static nlohmann::json expect_json(const ServiceReply& reply, const std::string& what);
  // Throws for an error status (4xx: InputError; others: runtime_error).
  static void expect_success(const ServiceReply& reply, const std::string& what);

 private:
  std::string base_url_;
  std::unique_ptr<httplib::Client> client_;
};

}  // namespace swingfree::cli
