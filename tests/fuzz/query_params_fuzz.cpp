// Query strings as cpp-httplib splits them, read by the routes' parameter readers (?wait=,
// ?limit=, ?format=, ?cursor=).
#include <httplib.h>

#include "fuzz_input.hpp"
#include "http_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  httplib::Request req;
  httplib::detail::parse_query_text(swingfree::fuzz::input_text(data, size), req.params);
  try {
    swingfree::server::http::number_param(req, "wait", 0, 60, 0);
    swingfree::server::http::number_param(req, "limit", 1, 1000, 100);
  } catch (const swingfree::server::http::HttpError&) {
  }
  try {
    swingfree::server::http::wants_csv(req);
  } catch (const swingfree::server::http::HttpError&) {
  }
  return 0;
}
