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

template <class Struct>
struct NumberField {
  const char* key;
  double Struct::*member;
  double si_per_user;  // core value = user value * si_per_user
  Range range;         // in user units
  const char* unit;    // the user unit, for messages ("" for none)
};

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
      target.*f.member = *v * f.si_per_user;
    }
  }
}

// Writes every field in user units.
template <class Struct>
void write_fields(std::span<const NumberField<Struct>> fields, const Struct& source,
                  nlohmann::json& out) {
  for (const auto& f : fields) out[f.key] = source.*f.member / f.si_per_user;
}

}  // namespace swingfree::api::detail
