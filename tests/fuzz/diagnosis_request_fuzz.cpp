// POST /v1/diagnoses bodies: model, runs with their run-log CSV texts, holdout, max_effects.
#include "fuzz_input.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/server/diagnosis_jobs.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return swingfree::fuzz::parse_or_refuse(data, size, [](const std::string& text) {
    swingfree::server::canonical_diagnosis_request(swingfree::api::parse_json_text(text));
  });
}
