#include "effects_json.hpp"

#include <limits>
#include <vector>

#include "number_fields.hpp"
#include "swingfree/sim/units.hpp"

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
      {"aero_drag",  // 1/m, quadratic drag -k |v| v on the payload
       {{"k", &Effects::aero_drag_per_m, 1.0, Range::non_negative(), "1/m"}}},
      {"cable_length",  // m, true cable length minus the measured hoist length
       {{"offset", &Effects::cable_length_offset_m, 1.0, Range::any(), "m"}}},
      {"sensor",  // the swing sensor: constant offsets (deg) and a reporting delay (s)
       {{"offset_tangential", &Effects::sensor_offset_tangential_rad, deg_to_rad(1.0),
         Range::open(-90.0, 90.0), "deg"},
        {"offset_radial", &Effects::sensor_offset_radial_rad, deg_to_rad(1.0),
         Range::open(-90.0, 90.0), "deg"},
        {"delay", &Effects::sensor_delay_s, 1.0, Range::non_negative(), "s"}}},
  };
  return kEffects;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// The drive chain of one axis ("drive": {"slew": {...}, ...}). Rates and lost motion are in deg/s
// and deg for slew and luff, m/s and m of cable for the hoist.
std::vector<NumberField<AxisEffects>> drive_fields(Axis axis) {
  const bool hoist = axis == Axis::hoist;
  const double joint = hoist ? 1.0 : deg_to_rad(1.0);
  const char* rate_unit = hoist ? "m/s" : "deg/s";
  const char* joint_unit = hoist ? "m" : "deg";
  return {
      {"transport_delay", &AxisEffects::transport_delay_s, 1.0, Range::non_negative(), "s"},
      {"deadband", &AxisEffects::deadband, joint, Range::non_negative(), rate_unit},
      {"rate_bias", &AxisEffects::rate_bias, joint, Range::any(), rate_unit},
      {"rate_max", &AxisEffects::rate_max, joint, Range::positive(), rate_unit},
      {"rate_min", &AxisEffects::rate_min, joint, Range{-kInf, 0.0, true, true}, rate_unit},
      {"lag", &AxisEffects::lag_s, 1.0, Range::non_negative(), "s"},
      {"coulomb_friction", &AxisEffects::coulomb_friction_V, 1.0, Range::non_negative(), "V"},
      {"coulomb_friction_width", &AxisEffects::coulomb_friction_width_rad_s, deg_to_rad(1.0),
       Range::positive(), "deg/s"},
      {"backlash", &AxisEffects::backlash, joint, Range::non_negative(), joint_unit},
      {"scale", &AxisEffects::scale, 1.0, Range::positive(), ""},
  };
}

void read_drive(const nlohmann::json& value, const std::string& path, Effects& effects) {
  const JsonObjectReader reader(value, path, {"slew", "luff", "hoist"});
  for (int a = 0; a < kAxisCount; ++a) {
    const Axis axis = static_cast<Axis>(a);
    const nlohmann::json* sub = reader.find(axis_name(axis));
    if (sub == nullptr) continue;
    const std::vector<NumberField<AxisEffects>> fields = drive_fields(axis);
    const std::span<const NumberField<AxisEffects>> span(fields);
    read_fields(JsonObjectReader(*sub, reader.path_of(axis_name(axis)), field_keys(span)), span,
                effects.of(axis));
  }
}

// The drive-chain fields that differ from the exact chain, per axis that has any.
nlohmann::json drive_to_json(const Effects& effects) {
  const AxisEffects exact{};
  nlohmann::json out = nlohmann::json::object();
  for (int a = 0; a < kAxisCount; ++a) {
    const Axis axis = static_cast<Axis>(a);
    nlohmann::json fields = nlohmann::json::object();
    for (const auto& f : drive_fields(axis)) {
      const double v = effects.of(axis).*f.member;
      if (v != exact.*f.member) fields[f.key] = user_value(v, f.scale);
    }
    if (!fields.empty()) out[axis_name(axis)] = std::move(fields);
  }
  return out;
}

}  // namespace

void read_effects(const nlohmann::json& value, const std::string& path, Effects& effects) {
  std::vector<std::string> keys;
  for (const EffectSpec& e : effect_specs()) keys.emplace_back(e.key);
  keys.emplace_back("drive");
  const JsonObjectReader reader(value, path, keys);
  if (const nlohmann::json* drive = reader.find("drive")) {
    read_drive(*drive, reader.path_of("drive"), effects);
  }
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
  nlohmann::json drive = drive_to_json(effects);
  if (!drive.empty()) out["drive"] = std::move(drive);
  return out;
}

}  // namespace swingfree::api::detail
