#include "drain_spike.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "solve_family.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree::detail {

namespace {

// Corrections of the seeded area on the servo alone.
constexpr int kSeedPasses = 3;

}  // namespace

std::optional<DrainSeed> DrainSpikes::seed(
    Axis a, const std::function<RateProfile(double)>& command_for) const {
  const std::optional<AxisServo> servo = axis_servo(r_, a, Saturation::allowed);
  if (!servo) return std::nullopt;
  const ServoParams& p = *servo->params;
  const double start_error = servo->start_error_rad;
  const ServoRestBand& band = servo->band;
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
  // The area from the spikes' nominal efficiency (each saturates the amplifier for about one
  // command sample, in which the joint runs at its saturated speed instead of draining), then
  // corrected on the servo with the spikes: the level after the first spike winds the error up
  // again, and the motor's own lag takes part of each spike.
  const double drain = (target - end_error) / p.gear_ratio;
  const double joint_per_spike =
      std::abs(servo_saturated_joint_speed(p, drain > 0.0)) / r_.sample_hz;
  const double efficiency = std::max(0.5, 1.0 - 2.0 * joint_per_spike / std::abs(drain));
  double area = drain / efficiency;
  const double first_share = split_ == DrainSplit::halves ? 0.5 : 0.0;
  for (int pass = 0; pass < kSeedPasses; ++pass) {
    const RateProfile plain = command_for(requested + kept - area);
    std::vector<double> t = plain.knot_times_s(), v = plain.knot_rates();
    add(a, first_share * area, (1.0 - first_share) * area, &t, &v);
    const double error = servo_end_position_error_rad(p, RateProfile(t, v), start_error);
    area += (target - error) / p.gear_ratio / efficiency;
  }
  return DrainSeed{first_share * area, (1.0 - first_share) * area, requested + kept - area};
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
  add_spike(end_area, on_grid(end_s), t, v);
  add_spike(first_area, on_grid(std::max(0.0, end_s - half_period_s)), t, v);
}

// A spike of signed area `area`: a triangle two command samples wide from start_s, its peak in
// proportion to the area, added to the knots (their union, the rates summed). Its shape does not
// change with its area, so neither do the time the amplifier saturates and the kick the joint
// gets change by jumps as a solve varies the area (a plateau of whole samples did).
void DrainSpikes::add_spike(double area, double start_s, std::vector<double>* t,
                            std::vector<double>* v) const {
  const double sample_s = 1.0 / r_.sample_hz;
  const RateProfile spike({start_s, start_s + sample_s, start_s + 2.0 * sample_s},
                          {0.0, area / sample_s, 0.0});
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
