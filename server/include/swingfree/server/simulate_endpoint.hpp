// POST /v1/simulate: one synchronous, bounded simulation of a command history on a model.
//
// Request: {"model": preset name or model JSON (default "paper-servo"),
//           "start": {"slew": deg, "luff": deg, "hoist": m},
//           "commands_csv": "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n..."  (or)
//           "bcb": {"slew": {"tp1", "tp2", "tf", "dist"}, ...}   (exactly one of the two),
//           "duration": s (default: end of commands + 4 pendulum periods), "sample_hz": Hz}
// The run is bounded: duration * sample_hz <= kMaxSimulateSamples.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace swingfree::server {

inline constexpr double kMaxSimulateSamples = 100000;

struct SimulateResponse {
  std::string body;
  std::string content_type;
};

// Validates (api::InputError naming the field, or the CSV line and column) and runs. The answer
// is the run log as CSV (the nine run-log columns of docs/conventions.md) when csv, else JSON
// with one array per column plus "status" (completed or diverged).
SimulateResponse simulate_endpoint(const nlohmann::json& body, bool csv);

}  // namespace swingfree::server
