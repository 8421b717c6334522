// The "effects" object of the model JSON: one entry per effect, each an object of numeric fields.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "swingfree/sim/crane_model.hpp"

namespace swingfree::api::detail {

// Applies the effects given in value (an object) on top of effects; absent effects stay as they are.
void read_effects(const nlohmann::json& value, const std::string& path, Effects& effects);

// The active effects (any field non-zero), in user units; an empty object when none is.
nlohmann::json effects_to_json(const Effects& effects);

}  // namespace swingfree::api::detail
