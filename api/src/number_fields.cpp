#include "number_fields.hpp"

#include <cstdio>
#include <limits>

#include "swingfree/api/input_error.hpp"

namespace swingfree::api::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

Range Range::any() { return {-kInf, kInf, true, true}; }
Range Range::positive() { return {0.0, kInf, true, true}; }
Range Range::non_negative() { return {0.0, kInf, false, true}; }
Range Range::open(double lo, double hi) { return {lo, hi, true, true}; }

bool Range::contains(double v) const {
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::describe() const {
  if (hi == kInf) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (lo == -kInf) return (hi_open ? "< " : "<= ") + format_number(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
         format_number(hi) + (hi_open ? ")" : "]");
}

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

void check_range(double v, const Range& range, const std::string& path, std::string_view unit) {
  if (range.contains(v)) return;
  std::string suffix;
  if (!unit.empty()) suffix.append(" ").append(unit);
  throw InputError(error_code::out_of_range,
                   "must be " + range.describe() + suffix + ", got " + format_number(v) + suffix,
                   path);
}

}  // namespace swingfree::api::detail
