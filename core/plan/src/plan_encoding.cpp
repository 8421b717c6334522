#include "swingfree/plan/plan_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "swingfree/sim/servo.hpp"

namespace swingfree {

namespace {
double clamp01(double v) { return std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0); }

// Joint units per motor radian of an axis.
double joint_per_motor(const CraneModel& m, Axis a) {
  const double per_drum_rad = a == Axis::hoist ? m.geometry.drum_radius_m : 1.0;
  return per_drum_rad / m.actuators.of(a).gear_ratio;
}
}  // namespace

double dead_zone_shortfall(const ManeuverRequest& r, Axis a, double distance) {
  if (r.model.actuators.model != ActuatorModel::servo || distance == 0.0) return 0.0;
  const ServoParams& p = r.model.actuators.of(a);
  if (p.ki_V_per_rad == 0.0) return 0.0;
  double rest_error = 0.0;
  if (!servo_rest_position_error(p, &rest_error)) return 0.0;
  // The motor stops where the integral path's voltage plus bias enters the dead-zone from the
  // side of the motion.
  const double stop_V = distance > 0.0 ? p.v_deadzone_V - p.v_bias_V : -p.v_deadzone_V - p.v_bias_V;
  return (stop_V / p.ki_V_per_rad - rest_error) * joint_per_motor(r.model, a);
}

PlanEncoding::PlanEncoding(const ManeuverRequest& r, bool free_distance)
    : free_distance_(free_distance) {
  for (int i = 0; i < kAxisCount; ++i) {
    const Axis a = static_cast<Axis>(i);
    AxisCoding& c = coding_[i];
    c.active = axis_moves(r, a);
    if (!c.active) continue;
    c.requested = requested_distance(r, a);
    c.speed_limit = speed_limit(r, a, c.requested);
    c.peak_rate_limit = r.saturation == Saturation::avoid ? c.speed_limit
                                                          : std::numeric_limits<double>::infinity();
    // Room for the dead-zone band (twice over, for windup) and 10 % of the distance.
    const ServoParams& p = r.model.actuators.of(a);
    const double band = p.ki_V_per_rad > 0.0
                            ? 2.0 * p.v_deadzone_V / p.ki_V_per_rad * joint_per_motor(r.model, a)
                            : 0.0;
    c.offset_range = 0.1 * std::abs(c.requested) + 2.0 * band;
    c.first = dimension_;
    dimension_ += free_distance ? 4 : 3;
  }
}

double PlanEncoding::tf_min(const AxisCoding& c, double distance, double time_limit_s) const {
  const double travel = std::abs(distance) / c.speed_limit;
  return std::min(time_limit_s, std::max(travel, kMinAxisDurationFraction * time_limit_s));
}

double PlanEncoding::pulse_sum_max(const AxisCoding& c, double distance, double tf_s) const {
  const double travel = std::abs(distance) / c.peak_rate_limit;
  return std::max(0.0, std::min(0.5 * tf_s, tf_s - travel));
}

ManeuverPlan PlanEncoding::decode(const double* x, double time_limit_s) const {
  ManeuverPlan plan;
  for (int i = 0; i < kAxisCount; ++i) {
    const AxisCoding& c = coding_[i];
    AxisManeuver& out = plan.axis[i];
    out.active = c.active;
    out.requested_distance = c.requested;
    if (!c.active) continue;
    const double* xa = x + c.first;
    const double distance =
        c.requested + (free_distance_ ? (2.0 * xa[3] - 1.0) * c.offset_range : 0.0);
    const double lo = tf_min(c, distance, time_limit_s);
    const double tf = lo + xa[0] * (time_limit_s - lo);
    const double s = xa[1] * pulse_sum_max(c, distance, tf);
    // At xa[1] = 1 the pulses may fill tf (no coast); the first one ends where the second
    // starts then, rather than a rounding error after it.
    const double tp2 = 2.0 * s * (1.0 - xa[2]);
    const double tp1 = std::min(2.0 * s * xa[2], tf - tp2);
    out.profile = BangCoastBang{tp1, tp2, tf, distance};
  }
  return plan;
}

std::vector<double> PlanEncoding::encode(const ManeuverPlan& plan, double time_limit_s) const {
  std::vector<double> x(static_cast<std::size_t>(dimension_), 0.5);
  for (int i = 0; i < kAxisCount; ++i) {
    const AxisCoding& c = coding_[i];
    if (!c.active) continue;
    const BangCoastBang& b = plan.axis[i].profile;
    double* xa = x.data() + c.first;
    const double distance = free_distance_ ? b.distance : c.requested;
    if (free_distance_ && c.offset_range > 0.0) {
      xa[3] = clamp01(0.5 + 0.5 * (b.distance - c.requested) / c.offset_range);
    }
    const double lo = tf_min(c, distance, time_limit_s);
    xa[0] = time_limit_s > lo ? clamp01((b.tf_s - lo) / (time_limit_s - lo)) : 0.0;
    const double tf = lo + xa[0] * (time_limit_s - lo);
    const double s_max = pulse_sum_max(c, distance, tf);
    const double sum = b.tp1_s + b.tp2_s;
    xa[1] = s_max > 0.0 ? clamp01(0.5 * sum / s_max) : 0.0;
    xa[2] = sum > 0.0 ? clamp01(b.tp1_s / sum) : 0.5;
  }
  return x;
}

}  // namespace swingfree
