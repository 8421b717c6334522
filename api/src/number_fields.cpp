#include "number_fields.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "swingfree/api/input_error.hpp"

namespace swingfree::api::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// `v` rounded to `digits` significant digits, as a double.
double round_to_digits(double v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return std::strtod(buf, nullptr);
}

// The shortest decimal among the user values that to_si maps onto si, given one of them (`user`).
// Those values form an interval of doubles (to_si is monotone); if some decimal of a number of
// digits lies in it, so does the one of those digits nearest to its midpoint.
double user_value_in(double user, const Scale& scale, double si) {
  double lo = user, hi = user;
  while (scale.to_si(std::nextafter(lo, -kInf)) == si) lo = std::nextafter(lo, -kInf);
  while (scale.to_si(std::nextafter(hi, kInf)) == si) hi = std::nextafter(hi, kInf);
  const double mid = lo + 0.5 * (hi - lo);
  for (int digits = 1; digits < 17; ++digits) {
    const double candidate = round_to_digits(mid, digits);
    if (candidate >= lo && candidate <= hi) return candidate;
  }
  return mid;
}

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

double user_value(double si, const Scale& scale) {
  const double nearest = scale.to_user(si);
  if (!std::isfinite(nearest)) return nearest;
  // A user value that reads back onto si: the nearest one or, after the two roundings (to_si when
  // read, to_user here), one a few units in the last place away.
  double up = nearest, down = nearest;
  for (int ulps = 0; ulps <= 4; ++ulps) {
    if (scale.to_si(up) == si) return user_value_in(up, scale, si);
    if (scale.to_si(down) == si) return user_value_in(down, scale, si);
    up = std::nextafter(up, kInf);
    down = std::nextafter(down, -kInf);
  }
  return nearest;  // no user value reads back onto si (one computed in core units)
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
