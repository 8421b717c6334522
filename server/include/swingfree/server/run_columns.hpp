// A run log as JSON columns in user units (t s, rates deg/s and m/s, joints deg and m, swing deg):
// the "run" of POST /v1/simulate and of the live sessions.
#pragma once

#include <span>

#include <nlohmann/json.hpp>

#include "swingfree/sim/simulator.hpp"

namespace swingfree::server {

// One array per run-log column (api::kRunLogColumns), one entry per sample.
nlohmann::json run_columns_json(std::span<const Sample> samples);

}  // namespace swingfree::server
