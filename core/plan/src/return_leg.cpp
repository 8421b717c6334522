#include "return_leg.hpp"

#include <cmath>
#include <vector>

#include "slow_mode_hold.hpp"
#include "solve_family.hpp"
#include "swingfree/plan/metrics.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree::detail {

namespace {

// Regula falsi steps on the return's length, and how close to its target the error must end
// (in position tolerances): the solve polishes the rest.
constexpr int kMaxSizingSteps = 12;
constexpr double kSizingTolerance = 0.05;

}  // namespace

std::optional<ReturnLegSeed> return_leg_seed(
    const ManeuverRequest& r, Axis a,
    const std::function<RateProfile(double forward, double back)>& command_for) {
  const std::optional<AxisServo> servo = axis_servo(r, a, Saturation::avoid);
  if (!servo) return std::nullopt;
  const ServoParams& p = *servo->params;
  const double start_error = servo->start_error_rad;
  const ServoRestBand& band = servo->band;
  const ServoSlowMode mode = servo_slow_mode(p);
  if (mode.rate_per_s <= 0.0) return std::nullopt;
  const double requested = requested_distance(r, a);
  const double sign = requested >= 0.0 ? 1.0 : -1.0;
  // Motor rad, as the servo's error. The error grows towards the move's side while the axis
  // moves; the return aims a tolerance inside the band's edge there (the middle of a band
  // narrower than two tolerances): what it drains costs time.
  const double tolerance = r.position_tolerance_rad * p.gear_ratio;
  const double target = band.hi_rad - band.lo_rad < 2.0 * tolerance
                            ? 0.5 * (band.lo_rad + band.hi_rad)
                            : (sign > 0.0 ? band.hi_rad : band.lo_rad) - sign * tolerance;
  // The joint ends at the command's travel less the error the servo keeps beyond its start.
  const double kept = (target - start_error) / p.gear_ratio;
  const auto forward_for = [&](double back) { return requested + kept + sign * back; };

  // Without a return: the error where the command ends, and the joint's creep across the hold
  // window as slow_mode_hold() measures it (at rest the joint moves by what the error loses).
  const RateProfile plain = command_for(forward_for(0.0), 0.0);
  const double end_s = plain.end_time_s();
  const std::vector<double> errors = servo_position_errors_rad(
      p, plain, start_error,
      {end_s, end_s + longest_period_s(r),
       end_s + kResidualWindowPeriods * pendulum_period_s(r.model.geometry, r.end.cable_m)});
  if (std::abs(errors[1] - errors[2]) <= kHopelessCreep * tolerance) return std::nullopt;

  // How far the error ends beyond the target on the move's side; falls as the return grows.
  const auto beyond = [&](double back) {
    return sign * (servo_end_position_error_rad(p, command_for(forward_for(back), back),
                                                start_error) -
                   target);
  };
  double lo = 0.0, f_lo = sign * (errors[0] - target);
  if (f_lo <= 0.0) return std::nullopt;  // the plain command ends inside the band
  // A first bracket from the follow-up's shortfall, 1 - Km (kp + kf) / (1 + Km kp) = lag * rate
  // of every unit commanded back, the slow mode's own drain meanwhile left out (it only helps).
  const double most = std::abs(requested);
  double hi = std::min(most, f_lo / p.gear_ratio / (mode.lag_s * mode.rate_per_s));
  double f_hi = beyond(hi);
  while (f_hi > 0.0 && hi < most) {
    lo = hi, f_lo = f_hi;
    hi = std::min(most, 2.0 * hi);
    f_hi = beyond(hi);
  }
  if (f_hi > 0.0) return std::nullopt;
  // Illinois regula falsi: the error is nearly linear in the return's length.
  double side = 0.0;
  for (int step = 0; step < kMaxSizingSteps; ++step) {
    const double back = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    const double f = beyond(back);
    if (std::abs(f) <= kSizingTolerance * tolerance) {
      return ReturnLegSeed{forward_for(back), back};
    }
    if (f > 0.0) {
      lo = back, f_lo = f;
      if (side > 0.0) f_hi *= 0.5;
      side = 1.0;
    } else {
      hi = back, f_hi = f;
      if (side < 0.0) f_lo *= 0.5;
      side = -1.0;
    }
  }
  return ReturnLegSeed{forward_for(hi), hi};
}

}  // namespace swingfree::detail
