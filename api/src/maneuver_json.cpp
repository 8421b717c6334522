#include "swingfree/api/maneuver_json.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/api/start_configuration.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::api {

namespace {

using detail::NumberField;
using detail::Range;
using nlohmann::json;

// Numeric options ("max_duration", which may be left out, the "saturation" and "basis" choices
// and "robust_cable_length" are read separately).
const std::array<NumberField<ManeuverRequest>, 4> kOptionFields = {{
    {"residual_tolerance_pct", &ManeuverRequest::residual_tolerance_pct, 1.0, Range::positive(),
     "%"},
    {"position_tolerance_deg", &ManeuverRequest::position_tolerance_rad, deg_to_rad(1.0),
     Range::positive(), "deg"},
    {"cable_tolerance_m", &ManeuverRequest::cable_tolerance_m, 1.0, Range::positive(), "m"},
    {"sample_hz", &ManeuverRequest::sample_hz, 1.0, Range{0.0, 10000.0, true, false}, "Hz"},
}};

// Core validate() fields that the wire spells with their unit.
struct PathRename {
  const char* core;
  const char* wire;
};
constexpr std::array<PathRename, 2> kCorePathRenames = {{
    {"options.position_tolerance", "options.position_tolerance_deg"},
    {"options.cable_tolerance", "options.cable_tolerance_m"},
}};

constexpr const char* kSaturationKey = "saturation";
constexpr const char* kBasisKey = "basis";
constexpr const char* kMaxDurationKey = "max_duration";
constexpr const char* kRobustKey = "robust_cable_length";

// 12 significant digits absorb the rounding of unit conversions (deg <-> rad, per-degree gains),
// so the canonical JSON of a parsed canonical request is byte-identical to it.
double round_significant(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return std::strtod(text, nullptr);
}

void round_numbers(json& value) {
  if (value.is_number_float()) {
    value = round_significant(value.get<double>());
  } else if (value.is_structured()) {
    for (json& item : value) round_numbers(item);
  }
}

// Angles to 0.01 deg, cable lengths to 1 mm: the service's cache grid.
double quantize(double v, double per_unit) { return std::round(v * per_unit) / per_unit; }

json configuration_to_json(const StartConfiguration& c) {
  return {{"slew", quantize(rad_to_deg(c.slew_rad), 100.0)},
          {"luff", quantize(rad_to_deg(c.luff_rad), 100.0)},
          {"hoist", quantize(c.cable_m, 1000.0)}};
}

const json& required(const JsonObjectReader& reader, const char* key) {
  const json* value = reader.find(key);
  if (value == nullptr) {
    throw InputError(error_code::missing_field, "required field is missing", reader.path_of(key));
  }
  return *value;
}

// One of `choices` (the enum values in the same order); invalid_value naming them otherwise.
template <class Enum, std::size_t N>
Enum read_choice(const JsonObjectReader& reader, const char* key,
                 const std::array<const char*, N>& choices, Enum fallback) {
  const auto text = reader.string(key);
  if (!text) return fallback;
  std::string known;
  for (std::size_t i = 0; i < N; ++i) {
    if (*text == choices[i]) return static_cast<Enum>(i);
    known += (i == 0 ? "\"" : ", \"") + std::string(choices[i]) + "\"";
  }
  throw InputError(error_code::invalid_value, "must be one of " + known + ", got \"" + *text + "\"",
                   reader.path_of(key));
}

constexpr std::array<const char*, 2> kObjectiveNames = {"residual", "min_time"};
constexpr std::array<const char*, 2> kSaturationNames = {"allowed", "avoid"};
constexpr std::array<const char*, 3> kBasisNames = {"bang_coast_bang", "shaped_step",
                                                    "piecewise_linear"};
static_assert(static_cast<int>(Basis::bang_coast_bang) == 0 &&
              static_cast<int>(Basis::shaped_step) == 1 &&
              static_cast<int>(Basis::piecewise_linear) == 2);
static_assert(static_cast<int>(Objective::residual) == 0 &&
              static_cast<int>(Objective::min_time) == 1);
static_assert(static_cast<int>(Saturation::allowed) == 0 &&
              static_cast<int>(Saturation::avoid) == 1);

std::optional<CableInterval> read_robust(const JsonObjectReader& options) {
  const json* value = options.find(kRobustKey);
  if (value == nullptr || value->is_null()) return std::nullopt;
  const std::string path = options.path_of(kRobustKey);
  if (!value->is_array() || value->size() != 2) {
    throw InputError(error_code::wrong_type,
                     "expected [lo, hi] (two cable lengths in m) or null, got " +
                         (value->is_array() ? std::to_string(value->size()) + " elements"
                                            : json_type_name(*value)),
                     path);
  }
  return CableInterval{json_number((*value)[0], json_path(path, std::size_t{0})),
                       json_number((*value)[1], json_path(path, std::size_t{1}))};
}

// max_duration: seconds in (0, kMaxManeuverDuration_s], or null / absent for the optimizer's own
// time horizon.
std::optional<double> read_max_duration(const JsonObjectReader& options) {
  const json* value = options.find(kMaxDurationKey);
  if (value == nullptr || value->is_null()) return std::nullopt;
  const std::string path = options.path_of(kMaxDurationKey);
  const double v = json_number(*value, path);
  if (!(v > 0.0 && v <= kMaxManeuverDuration_s)) {
    char text[120];
    std::snprintf(text, sizeof text, "must be in (0, %g] s or null, got %g",
                  kMaxManeuverDuration_s, v);
    throw InputError(error_code::out_of_range, text, path);
  }
  return v;
}

void read_options(const json& value, ManeuverRequest& r) {
  const std::span<const NumberField<ManeuverRequest>> fields(kOptionFields);
  std::vector<std::string> keys = detail::field_keys(fields);
  keys.emplace_back(kSaturationKey);
  keys.emplace_back(kBasisKey);
  keys.emplace_back(kMaxDurationKey);
  keys.emplace_back(kRobustKey);
  const JsonObjectReader options(value, "options", keys);
  detail::read_fields(options, fields, r);
  r.saturation = read_choice(options, kSaturationKey, kSaturationNames, r.saturation);
  const json* basis = options.find(kBasisKey);
  if (basis != nullptr && !basis->is_null()) {
    r.basis = read_choice(options, kBasisKey, kBasisNames, Basis::bang_coast_bang);
  }
  r.max_duration_s = read_max_duration(options);
  r.robust_cable_m = read_robust(options);
}

// The request as written, fully checked field by field but neither quantized nor validated.
ManeuverRequest read_request(const json& body) {
  const JsonObjectReader reader(body, "", {"start", "end", "model", "objective", "options"});
  ManeuverRequest r;
  r.start = start_configuration_from_json(required(reader, "start"), "start");
  r.end = start_configuration_from_json(required(reader, "end"), "end");
  if (const json* model = reader.find("model")) r.model = model_from_json(*model, "model");
  r.objective = read_choice(reader, "objective", kObjectiveNames, r.objective);
  if (const json* options = reader.find("options")) read_options(*options, r);
  return r;
}

std::string wire_path(const std::string& core_field) {
  for (const PathRename& rename : kCorePathRenames) {
    if (core_field == rename.core) return rename.wire;
  }
  return core_field;
}

// The first problem validate() finds as an InputError; the others are listed by field.
void throw_if_invalid(const ManeuverRequest& r) {
  const std::vector<RequestIssue> issues = validate(r);
  if (issues.empty()) return;
  const RequestIssue& first = issues.front();
  std::string message = first.message;
  for (std::size_t i = 1; i < issues.size(); ++i) {
    message += (i == 1 ? " (also invalid: " : ", ") + wire_path(issues[i].field);
  }
  if (issues.size() > 1) message += ")";
  // A choice that cannot work (nothing to move, a basis the objective does not plan in, a servo
  // that cannot move its axis) is an invalid value; everything else validate() checks is a
  // number out of its range.
  const bool choice = first.field == "end" || first.field == "options.basis" ||
                      first.field.rfind("model.", 0) == 0;
  throw InputError(choice ? error_code::invalid_value : error_code::out_of_range, message,
                   wire_path(first.field));
}

}  // namespace

ManeuverRequest parse_maneuver_request(const json& body) {
  // Reading the canonical JSON back applies its quantization and rounding to the request.
  const ManeuverRequest r = read_request(maneuver_request_to_json(read_request(body)));
  throw_if_invalid(r);
  return r;
}

ManeuverRequest parse_maneuver_request_text(std::string_view json_text) {
  return parse_maneuver_request(parse_json_text(json_text));
}

json maneuver_request_to_json(const ManeuverRequest& r) {
  json model = model_to_json(r.model);
  round_numbers(model);
  json options = json::object();
  detail::write_fields(std::span<const NumberField<ManeuverRequest>>(kOptionFields), r, options);
  round_numbers(options);
  options[kSaturationKey] = kSaturationNames[static_cast<int>(r.saturation)];
  // The basis as planned: a residual request that leaves it out means bang-coast-bang; a
  // min_time one, the shortest of the min_time families (null).
  if (r.basis) {
    options[kBasisKey] = kBasisNames[static_cast<int>(*r.basis)];
  } else {
    options[kBasisKey] = r.objective == Objective::residual
                             ? json(kBasisNames[static_cast<int>(Basis::bang_coast_bang)])
                             : json(nullptr);
  }
  options[kMaxDurationKey] =
      r.max_duration_s ? json(round_significant(*r.max_duration_s)) : json(nullptr);
  options[kRobustKey] =
      r.robust_cable_m ? json::array({round_significant(r.robust_cable_m->lo_m),
                                      round_significant(r.robust_cable_m->hi_m)})
                       : json(nullptr);
  return {{"start", configuration_to_json(r.start)},
          {"end", configuration_to_json(r.end)},
          {"model", std::move(model)},
          {"objective", kObjectiveNames[static_cast<int>(r.objective)]},
          {"options", std::move(options)}};
}

}  // namespace swingfree::api
