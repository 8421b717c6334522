// Model JSON <-> swingfree::CraneModel (format and defaults: docs/model-json.md). User units at
// the edge: geometry in m and m/s^2; servo gains per motor degree as in the seed paper's Table 2
// (kf, kp in V/(deg/s), ki in V/deg, km in (deg/s)/V), tau in s, voltages in V; effects in deg,
// m/s^2 and 1/s. Every field is optional and defaults to its preset's value.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "swingfree/sim/crane_model.hpp"

namespace swingfree::api {

// A model from JSON: a preset name (string) or an object whose optional "preset" is its base
// (default "paper-servo"). Validates every field; throws InputError with paths below `path`
// (e.g. path "model" gives "model.actuators.slew.km").
CraneModel model_from_json(const nlohmann::json& value, const std::string& path = "");

// model_from_json of JSON text (invalid text -> InputError invalid_json).
CraneModel model_from_text(std::string_view json_text);

// The full resolved model in user units: every geometry and servo field, the actuator model, and
// the active effects. Each number is the shortest decimal that reads back to m's value: a preset
// lists Table 2 as printed, model_from_json(model_to_json(m)) reproduces a model read from JSON
// bit for bit, and one computed in core units to within a unit in the last place.
nlohmann::json model_to_json(const CraneModel& model);

// Preset names, in a stable order: "paper-servo", "paper-ideal".
std::vector<std::string> preset_names();

// The preset of that name; InputError invalid_value at `path` for an unknown name.
CraneModel preset_model(std::string_view name, const std::string& path = "");

}  // namespace swingfree::api
