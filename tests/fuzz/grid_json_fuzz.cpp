// Precompute grids (`swingfree precompute --grid`).
#include "fuzz_input.hpp"
#include "swingfree/api/grid_json.hpp"
#include "swingfree/api/json_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return swingfree::fuzz::parse_or_refuse(data, size, [](const std::string& text) {
    swingfree::api::expand_grid(swingfree::api::parse_json_text(text));
  });
}
