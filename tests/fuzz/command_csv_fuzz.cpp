// Command CSV (POST /v1/simulate commands_csv, `swingfree simulate --commands`).
#include <sstream>

#include "fuzz_input.hpp"
#include "swingfree/api/run_log_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return swingfree::fuzz::parse_or_refuse(data, size, [](const std::string& text) {
    std::istringstream in(text);
    swingfree::api::read_command_csv(in);
  });
}
