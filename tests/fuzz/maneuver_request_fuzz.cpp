// POST /v1/maneuvers bodies: the request parser, and the canonical form of what it accepts.
#include "fuzz_input.hpp"
#include "swingfree/api/maneuver_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return swingfree::fuzz::parse_or_refuse(data, size, [](const std::string& text) {
    const auto request = swingfree::api::parse_maneuver_request_text(text);
    // What was accepted must serialize, and read back.
    swingfree::api::parse_maneuver_request(swingfree::api::maneuver_request_to_json(request));
  });
}
