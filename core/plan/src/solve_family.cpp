#include "solve_family.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace swingfree::detail {

std::optional<AxisServo> axis_servo(const ManeuverRequest& r, Axis a, Saturation mode) {
  if (a == Axis::hoist || r.model.actuators.model != ActuatorModel::servo ||
      r.saturation != mode) {
    return std::nullopt;
  }
  AxisServo out;
  out.params = &r.model.actuators.of(a);
  if (!servo_rest_position_error(*out.params, &out.start_error_rad) ||
      !servo_rest_band(*out.params, &out.band)) {
    return std::nullopt;
  }
  return out;
}

std::array<AxisSetup, kAxisCount> axis_setups(const ManeuverRequest& r) {
  std::array<AxisSetup, kAxisCount> out{};
  for (int i = 0; i < kAxisCount; ++i) {
    const Axis a = static_cast<Axis>(i);
    AxisSetup& s = out[i];
    s.requested = requested_distance(r, a);
    s.active = s.requested != 0.0;
    s.tolerance = a == Axis::hoist ? r.cable_tolerance_m : r.position_tolerance_rad;
    if (!s.active) continue;
    s.speed_limit = speed_limit(r, a, s.requested);
    if (!std::isfinite(s.speed_limit)) s.speed_limit = yardstick_speed(r, a, s.requested);
  }
  return out;
}

double level_ramp_s(const ManeuverRequest& r) { return std::max(kMinRamp_s, 2.0 / r.sample_hz); }

double coast_fraction(Axis a, double fraction) {
  return a == Axis::hoist ? std::min(fraction, 1.0) : fraction;
}

// The corners of a profile fall between samples, and a plan flown with exact corners would not
// be the one the sampled command history delivers.
RateProfile on_sample_grid(const RateProfile& exact, double sample_s) {
  const double end_s = exact.end_time_s();
  std::vector<double> gt, gv;
  const auto keep = [&](double at, double rate) {
    // Drop the middle of three collinear knots.
    const std::size_t n = gt.size();
    if (n >= 2) {
      const double slope_before = (gv[n - 1] - gv[n - 2]) / (gt[n - 1] - gt[n - 2]);
      const double slope_after = (rate - gv[n - 1]) / (at - gt[n - 1]);
      if (std::abs(slope_after - slope_before) <= 1e-12 * (1.0 + std::abs(slope_before))) {
        gt.back() = at;
        gv.back() = rate;
        return;
      }
    }
    gt.push_back(at);
    gv.push_back(rate);
  };
  // Up to the first sample at or after the end, where the sampled history reaches zero.
  const int last = static_cast<int>(std::ceil(end_s / sample_s - 1e-9));
  for (int k = 0; k <= last; ++k) keep(k * sample_s, k < last ? exact.rate_at(k * sample_s) : 0.0);
  return RateProfile(std::move(gt), std::move(gv));
}

}  // namespace swingfree::detail
