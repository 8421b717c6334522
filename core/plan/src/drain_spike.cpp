#include "drain_spike.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree::detail {

namespace {

// The spike's commanded speed, in saturated joint speeds: the spike moves the position error by
// about (1 - 1/kDrainOverspeed) of its area and the joint by the rest. Its ramps take one
// command sample.
constexpr double kDrainOverspeed = 20.0;
// Corrections of the seeded area on the servo alone.
constexpr int kSeedPasses = 3;

}  // namespace

std::optional<DrainSeed> DrainSpikes::seed(
    Axis a, const std::function<RateProfile(double)>& command_for) const {
  if (a == Axis::hoist || r_.model.actuators.model != ActuatorModel::servo ||
      r_.saturation != Saturation::allowed) {
    return std::nullopt;
  }
  const ServoParams& p = r_.model.actuators.of(a);
  double start_error = 0.0;
  ServoRestBand band;
  if (!servo_rest_position_error(p, &start_error) || !servo_rest_band(p, &band)) {
    return std::nullopt;
  }
  // The band's middle: margin both ways for a servo that is not exactly the model. The joint
  // ends at the command's travel less the error the servo keeps beyond its start error.
  const double target = 0.5 * (band.lo_rad + band.hi_rad);
  const double kept = (target - start_error) / p.gear_ratio;
  const double requested = requested_distance(r_, a);
  const double end_error =
      servo_end_position_error_rad(p, command_for(requested + kept), start_error);
  // Within a tolerance of the band, the integral path moves the joint by less than that. Beyond
  // it, even where that path would bring the joint within its tolerance by the hold, draining
  // pays: a joint that creeps after tf drags the payload with it.
  const double tolerance = r_.position_tolerance_rad * p.gear_ratio;
  if (end_error >= band.lo_rad - tolerance && end_error <= band.hi_rad + tolerance) {
    return std::nullopt;
  }
  // The area from the spikes' nominal efficiency, then corrected on the servo with the spikes:
  // the level after the first spike winds the error up again, and the motor's own lag takes
  // part of each spike.
  const double efficiency = 1.0 - 1.0 / kDrainOverspeed;
  double area = (target - end_error) / p.gear_ratio / efficiency;
  for (int pass = 0; pass < kSeedPasses; ++pass) {
    const RateProfile plain = command_for(requested + kept - area);
    std::vector<double> t = plain.knot_times_s(), v = plain.knot_rates();
    add(a, 0.5 * area, 0.5 * area, &t, &v);
    const double error = servo_end_position_error_rad(p, RateProfile(t, v), start_error);
    area += (target - error) / p.gear_ratio / efficiency;
  }
  return DrainSeed{0.5 * area, 0.5 * area, requested + kept - area};
}

void DrainSpikes::add(Axis a, double first_area, double end_area, std::vector<double>* t,
                      std::vector<double>* v) const {
  // A solve step cannot send a spike, and every later simulation, far out: each drains at most
  // a tenth of the move plus twice the rest band.
  const ServoParams& p = r_.model.actuators.of(a);
  ServoRestBand band;
  const double band_width = servo_rest_band(p, &band) ? band.hi_rad - band.lo_rad : 0.0;
  const double most = 0.1 * std::abs(requested_distance(r_, a)) + 2.0 * band_width / p.gear_ratio;
  first_area = std::clamp(first_area, -most, most);
  end_area = std::clamp(end_area, -most, most);
  // On the command sample grid: the sampled command history flies them as they are.
  const double sample_s = 1.0 / r_.sample_hz;
  const auto on_grid = [&](double at) { return std::ceil(at / sample_s - 1e-9) * sample_s; };
  const double end_s = t->back();
  const double half_period_s = 0.5 * pendulum_period_s(r_.model.geometry, r_.end.cable_m);
  add_spike(a, end_area, on_grid(end_s), t, v);
  add_spike(a, first_area, on_grid(std::max(0.0, end_s - half_period_s)), t, v);
}

// A spike of signed area `area` at kDrainOverspeed times the saturated speed (a triangle when
// smaller), ramps and plateau of whole command samples, from start_s; added to the knots: their
// union, the rates summed.
void DrainSpikes::add_spike(Axis a, double area, double start_s, std::vector<double>* t,
                            std::vector<double>* v) const {
  const double peak =
      kDrainOverspeed * std::abs(servo_saturated_joint_speed(r_.model.actuators.of(a), area > 0.0));
  const double ramp_s = 1.0 / r_.sample_hz;
  const double samples = std::ceil(std::max(0.0, std::abs(area) / peak - ramp_s) / ramp_s);
  const double plateau_s = samples * ramp_s;
  const double level = area / (plateau_s + ramp_s);
  const RateProfile spike({start_s, start_s + ramp_s, start_s + ramp_s + plateau_s,
                           start_s + 2.0 * ramp_s + plateau_s},
                          {0.0, level, level, 0.0});
  const RateProfile command(*t, *v);
  std::vector<double> times = *t;
  times.insert(times.end(), spike.knot_times_s().begin(), spike.knot_times_s().end());
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  v->clear();
  // Rates just after each knot; both profiles are continuous, so this is their sum everywhere.
  for (double at : times) v->push_back(command.rate_at(at) + spike.rate_at(at));
  *t = std::move(times);
}
}  // namespace swingfree::detail
