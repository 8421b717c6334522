// Unit conversions. The core works in SI units and radians; degrees appear only at user-facing
// edges (JSON, CSV, CLI), where api/ converts with these helpers.
#pragma once

#include <numbers>

namespace swingfree {

inline constexpr double kPi = std::numbers::pi;

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

}  // namespace swingfree
