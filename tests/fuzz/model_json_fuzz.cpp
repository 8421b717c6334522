// Model JSON (request "model" fields, --model files): parse, and round-trip what is accepted.
#include "fuzz_input.hpp"
#include "swingfree/api/model_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return swingfree::fuzz::parse_or_refuse(data, size, [](const std::string& text) {
    const auto model = swingfree::api::model_from_text(text);
    swingfree::api::model_from_json(swingfree::api::model_to_json(model));
  });
}
