#include "effects_json.hpp"

#include <vector>

#include "number_fields.hpp"
#include "swingfree/core/units.hpp"

namespace swingfree::api::detail {

namespace {

// One effect: its key in "effects" and its fields. A new effect is one more entry in kEffects
// (after its fields exist in swingfree::Effects).
struct EffectSpec {
  const char* key;
  std::vector<NumberField<Effects>> fields;
};

const std::vector<EffectSpec>& effect_specs() {
  static const std::vector<EffectSpec> kEffects = {
      {"initial_swing",  // deg, from the rest direction
       {{"tangential", &Effects::initial_swing_tangential_rad, deg_to_rad(1.0),
         Range::open(-90.0, 90.0), "deg"},
        {"radial", &Effects::initial_swing_radial_rad, deg_to_rad(1.0),
         Range::open(-90.0, 90.0), "deg"}}},
      {"wind",  // m/s^2, steady horizontal acceleration on the payload, world frame
       {{"x", &Effects::wind_x_mps2, 1.0, Range::any(), "m/s^2"},
        {"y", &Effects::wind_y_mps2, 1.0, Range::any(), "m/s^2"}}},
      {"swing_damping",  // 1/s, linear damping of the payload velocity relative to the boom tip
       {{"rate", &Effects::swing_damping_per_s, 1.0, Range::non_negative(), "1/s"}}},
  };
  return kEffects;
}

}  // namespace

void read_effects(const nlohmann::json& value, const std::string& path, Effects& effects) {
  std::vector<std::string> keys;
  for (const EffectSpec& e : effect_specs()) keys.emplace_back(e.key);
  const JsonObjectReader reader(value, path, keys);
  for (const EffectSpec& e : effect_specs()) {
    const nlohmann::json* sub = reader.find(e.key);
    if (sub == nullptr) continue;
    const std::span<const NumberField<Effects>> fields(e.fields);
    read_fields(JsonObjectReader(*sub, reader.path_of(e.key), field_keys(fields)), fields,
                effects);
  }
}

nlohmann::json effects_to_json(const Effects& effects) {
  nlohmann::json out = nlohmann::json::object();
  for (const EffectSpec& e : effect_specs()) {
    bool active = false;
    for (const auto& f : e.fields) active = active || effects.*f.member != 0.0;
    if (!active) continue;
    nlohmann::json fields = nlohmann::json::object();
    write_fields(std::span<const NumberField<Effects>>(e.fields), effects, fields);
    out[e.key] = std::move(fields);
  }
  return out;
}

}  // namespace swingfree::api::detail
