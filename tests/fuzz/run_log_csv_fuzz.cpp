// Run-log CSV (measured or simulated runs) and what the diagnosis makes of one.
#include <sstream>

#include "fuzz_input.hpp"
#include "swingfree/api/diagnosis_runs.hpp"
#include "swingfree/api/run_log_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return swingfree::fuzz::parse_or_refuse(data, size, [](const std::string& text) {
    std::istringstream in(text);
    const auto log = swingfree::api::read_run_log_csv(in);
    swingfree::api::measured_run_from_log(log, "fuzz");
  });
}
