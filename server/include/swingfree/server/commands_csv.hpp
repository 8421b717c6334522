// The command history of a maneuver result as CSV: the first four run-log columns
// `t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate` (s, deg/s, deg/s, m/s), directly usable as a
// `swingfree simulate --commands` file.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace swingfree::server {

// From result["commands"] = {t[], slew_rate[], luff_rate[], hoist_rate[]}. Throws
// std::runtime_error naming the field when the result lacks them or their lengths differ.
std::string commands_csv(const nlohmann::json& result);

}  // namespace swingfree::server
