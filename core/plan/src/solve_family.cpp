#include "solve_family.hpp"

#include <algorithm>
#include <cmath>

namespace swingfree::detail {

std::array<AxisSetup, kAxisCount> axis_setups(const ManeuverRequest& r) {
  std::array<AxisSetup, kAxisCount> out{};
  for (int i = 0; i < kAxisCount; ++i) {
    const Axis a = static_cast<Axis>(i);
    AxisSetup& s = out[i];
    s.requested = requested_distance(r, a);
    s.active = s.requested != 0.0;
    if (!s.active) continue;
    s.speed_limit = speed_limit(r, a, s.requested);
    if (!std::isfinite(s.speed_limit)) s.speed_limit = yardstick_speed(r, a, s.requested);
    s.tolerance = a == Axis::hoist ? r.cable_tolerance_m : r.position_tolerance_rad;
  }
  return out;
}

double level_ramp_s(const ManeuverRequest& r) { return std::max(kMinRamp_s, 2.0 / r.sample_hz); }

}  // namespace swingfree::detail
