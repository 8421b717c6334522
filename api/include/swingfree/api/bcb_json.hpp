// Bang-coast-bang spec JSON (`swingfree simulate --bcb`): per axis the seed paper's Table 3
// parameters, {"slew": {"tp1": s, "tp2": s, "tf": s, "dist": deg}, "luff": {... deg},
// "hoist": {... "dist": m}}. Each axis is optional (absent: no motion); within an axis every
// field is required.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/rate_profile.hpp"

namespace swingfree::api {

// One axis' profile in core units (dist in rad, or m for hoist). Throws InputError at e.g.
// "luff.tp2" for a negative pulse, a pulse pair longer than tf (negative coast) or tf <= 0.
BangCoastBang bcb_from_json(const nlohmann::json& value, Axis axis, const std::string& path);

// The joint commands of a whole spec.
JointCommands bcb_commands_from_json(const nlohmann::json& value, const std::string& path = "");

// bcb_commands_from_json of JSON text.
JointCommands bcb_commands_from_text(std::string_view json_text);

}  // namespace swingfree::api
