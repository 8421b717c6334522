#include "swingfree/api/model_json.hpp"

#include <array>
#include <span>

#include "effects_json.hpp"
#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/sim/servo.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::api {

namespace {

using detail::NumberField;
using detail::Range;
using detail::Scale;
using nlohmann::json;

const std::array<NumberField<CraneGeometry>, 5> kGeometryFields = {{
    {"boom_length", &CraneGeometry::boom_length_m, 1.0, Range::positive(), "m"},
    {"pivot_offset", &CraneGeometry::pivot_offset_m, 1.0, Range::any(), "m"},
    {"drum_radius", &CraneGeometry::drum_radius_m, 1.0, Range::positive(), "m"},
    {"cable_length", &CraneGeometry::cable_length_m, 1.0, Range::positive(), "m"},
    {"gravity", &CraneGeometry::gravity_mps2, 1.0, Range::positive(), "m/s^2"},
}};

// Gains per motor degree at the edge, per motor radian in the core: divided by one degree in rad,
// as the core's presets convert Table 2.
constexpr Scale kPerDeg = Scale::per(deg_to_rad(1.0));

const std::array<NumberField<ServoParams>, 10> kServoFields = {{
    {"kf", &ServoParams::kf_V_s_per_rad, kPerDeg, Range::non_negative(), "V/(deg/s)"},
    {"kp", &ServoParams::kp_V_s_per_rad, kPerDeg, Range::non_negative(), "V/(deg/s)"},
    {"ki", &ServoParams::ki_V_per_rad, kPerDeg, Range::non_negative(), "V/deg"},
    {"v_min", &ServoParams::v_min_V, 1.0, Range::any(), "V"},
    {"v_max", &ServoParams::v_max_V, 1.0, Range::any(), "V"},
    {"v_deadzone", &ServoParams::v_deadzone_V, 1.0, Range::non_negative(), "V"},
    {"v_bias", &ServoParams::v_bias_V, 1.0, Range::any(), "V"},
    {"km", &ServoParams::km_rad_per_V_s, deg_to_rad(1.0), Range::positive(), "(deg/s)/V"},
    {"tau", &ServoParams::tau_s, 1.0, Range::positive(), "s"},
    {"gear_ratio", &ServoParams::gear_ratio, 1.0, Range::positive(), ""},
}};

constexpr std::array<Axis, kAxisCount> kAxes = {Axis::slew, Axis::luff, Axis::hoist};

struct Preset {
  const char* name;
  CraneModel (*make)();
};
constexpr std::array<Preset, 2> kPresets = {{
    {"paper-servo", paper_servo_model},
    {"paper-ideal", paper_ideal_model},
}};

const char* actuator_model_name(ActuatorModel m) {
  return m == ActuatorModel::servo ? "servo" : "ideal";
}

// Cross-field checks of one servo: a usable saturation band and a rest state to start from.
void validate_servo(const ServoParams& p, const std::string& path) {
  if (!(p.v_min_V < p.v_max_V)) {
    throw InputError(error_code::out_of_range,
                     "must be greater than v_min (" + detail::format_number(p.v_min_V) +
                         " V), got " + detail::format_number(p.v_max_V),
                     json_path(path, "v_max"));
  }
  double rest_error_rad = 0.0;
  if (!servo_rest_position_error(p, &rest_error_rad)) {
    throw InputError(error_code::out_of_range,
                     "the servo has no rest state: the bias " +
                         detail::format_number(p.v_bias_V) +
                         " V beyond the dead-zone cannot be held by ki within [v_min, v_max]",
                     json_path(path, "v_bias"));
  }
}

void read_servo(const json& value, const std::string& path, ServoParams& servo) {
  const std::span<const NumberField<ServoParams>> fields(kServoFields);
  detail::read_fields(JsonObjectReader(value, path, detail::field_keys(fields)), fields, servo);
}

void read_actuators(const json& value, const std::string& path, Actuators& actuators) {
  const JsonObjectReader reader(value, path, {"model", "slew", "luff", "hoist"});
  if (const auto model = reader.string("model")) {
    if (*model == "servo") {
      actuators.model = ActuatorModel::servo;
    } else if (*model == "ideal") {
      actuators.model = ActuatorModel::ideal;
    } else {
      throw InputError(error_code::invalid_value,
                       "must be \"servo\" or \"ideal\", got \"" + *model + "\"",
                       reader.path_of("model"));
    }
  }
  for (Axis axis : kAxes) {
    if (const json* sub = reader.find(axis_name(axis))) {
      read_servo(*sub, reader.path_of(axis_name(axis)), actuators.of(axis));
    }
  }
}

CraneModel model_from_object(const json& value, const std::string& path) {
  const JsonObjectReader reader(value, path, {"preset", "geometry", "actuators", "effects"});
  const auto preset = reader.string("preset");
  CraneModel model = preset ? preset_model(*preset, reader.path_of("preset")) : paper_servo_model();
  if (const json* sub = reader.find("geometry")) {
    const std::span<const NumberField<CraneGeometry>> fields(kGeometryFields);
    detail::read_fields(
        JsonObjectReader(*sub, reader.path_of("geometry"), detail::field_keys(fields)), fields,
        model.geometry);
  }
  if (const json* sub = reader.find("actuators")) {
    read_actuators(*sub, reader.path_of("actuators"), model.actuators);
  }
  if (const json* sub = reader.find("effects")) {
    detail::read_effects(*sub, reader.path_of("effects"), model.effects);
  }
  for (Axis axis : kAxes) {
    validate_servo(model.actuators.of(axis),
                   json_path(reader.path_of("actuators"), axis_name(axis)));
  }
  return model;
}

}  // namespace

CraneModel model_from_json(const json& value, const std::string& path) {
  if (value.is_string()) return preset_model(value.get<std::string>(), path);
  if (!value.is_object()) {
    throw InputError(error_code::wrong_type,
                     "expected a preset name or a model object, got " + json_type_name(value),
                     path);
  }
  return model_from_object(value, path);
}

CraneModel model_from_text(std::string_view json_text) {
  return model_from_json(parse_json_text(json_text));
}

json model_to_json(const CraneModel& model) {
  json geometry = json::object();
  detail::write_fields(std::span<const NumberField<CraneGeometry>>(kGeometryFields),
                       model.geometry, geometry);
  json actuators = {{"model", actuator_model_name(model.actuators.model)}};
  for (Axis axis : kAxes) {
    json servo = json::object();
    detail::write_fields(std::span<const NumberField<ServoParams>>(kServoFields),
                         model.actuators.of(axis), servo);
    actuators[axis_name(axis)] = std::move(servo);
  }
  return {{"geometry", std::move(geometry)},
          {"actuators", std::move(actuators)},
          {"effects", detail::effects_to_json(model.effects)}};
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const Preset& p : kPresets) names.emplace_back(p.name);
  return names;
}

CraneModel preset_model(std::string_view name, const std::string& path) {
  std::string known;
  for (const Preset& p : kPresets) {
    if (name == p.name) return p.make();
    known += (known.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError(error_code::invalid_value,
                   "unknown preset \"" + std::string(name) + "\" (presets: " + known + ")", path);
}

}  // namespace swingfree::api
