// Table-driven numeric JSON fields: each names its key, the struct member it fills, the factor from
// the user unit to the core's SI unit, and its valid range in user units. Reading and writing a
// group of fields from one table keeps parsing, validation and model_to_json in step.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "swingfree/api/json_reader.hpp"

namespace swingfree::api::detail {

// An interval of valid values, each end open or closed or unbounded.
struct Range {
  double lo;
  double hi;
  bool lo_open;
  bool hi_open;

  static Range any();
  static Range positive();      // > 0
  static Range non_negative();  // >= 0
  static Range open(double lo, double hi);

  bool contains(double v) const;
  std::string describe() const;  // e.g. "> 0" or "in (-90, 90)"
};

// How a user value becomes the core's: multiplied by the factor of its unit (deg -> rad: pi/180),
// or, for a quantity per user unit (V/deg -> V/rad), divided by it. Dividing is how the core's
// presets convert the seed paper's per-degree gains, so a gain read from JSON has the very bits
// of the preset that lists the same decimal.
class Scale {
 public:
  // Implicit, so that a field table's plain factor (1.0, deg_to_rad(1.0)) is a Scale.
  constexpr Scale(double factor) : factor_(factor) {}
  static constexpr Scale per(double factor) { return Scale(factor, true); }

  double to_si(double user) const { return per_ ? user / factor_ : user * factor_; }
  double to_user(double si) const { return per_ ? si * factor_ : si / factor_; }

 private:
  constexpr Scale(double factor, bool per) : factor_(factor), per_(per) {}
  double factor_;
  bool per_{false};
};

template <class Struct>
struct NumberField {
  const char* key;
  double Struct::*member;
  Scale scale;        // user unit -> core unit
  Range range;        // in user units
  const char* unit;   // the user unit, for messages ("" for none)
};

// The user value to write for the core value `si`: the shortest decimal that `scale.to_si` maps
// back onto `si` exactly. A value read from JSON therefore reads back to the same bits, and one
// typed with up to 15 significant digits (a preset's Table 2 decimal) is written as typed (two
// such decimals are further apart than the few doubles that convert to one core value). A core
// value that no user value converts to (one computed in core units) gets the nearest user value,
// which reads back within a unit in the last place.
double user_value(double si, const Scale& scale);

// A number for messages: shortest form that reads back the same to 9 digits.
std::string format_number(double v);

// Throws out_of_range naming path unless range contains v ("must be > 0 m, got -1").
void check_range(double v, const Range& range, const std::string& path,
                 std::string_view unit = "");

template <class Struct>
std::vector<std::string> field_keys(std::span<const NumberField<Struct>> fields) {
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.emplace_back(f.key);
  return keys;
}

// Sets every field the reader's object holds (checked against its range); leaves others as they
// are, so the target carries the defaults.
template <class Struct>
void read_fields(const JsonObjectReader& reader, std::span<const NumberField<Struct>> fields,
                 Struct& target) {
  for (const auto& f : fields) {
    if (const auto v = reader.number(f.key)) {
      check_range(*v, f.range, reader.path_of(f.key), f.unit);
      target.*f.member = f.scale.to_si(*v);
    }
  }
}

// Writes every field in user units (user_value).
template <class Struct>
void write_fields(std::span<const NumberField<Struct>> fields, const Struct& source,
                  nlohmann::json& out) {
  for (const auto& f : fields) out[f.key] = user_value(source.*f.member, f.scale);
}

}  // namespace swingfree::api::detail
