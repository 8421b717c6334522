#include "swingfree/plan/maneuver.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree {

const char* basis_name(Basis basis) {
  switch (basis) {
    case Basis::bang_coast_bang: return "bang_coast_bang";
    case Basis::shaped_step: return "shaped_step";
    case Basis::piecewise_linear: return "piecewise_linear";
  }
  return "?";
}

double AxisManeuver::tf_s() const {
  switch (basis) {
    case Basis::shaped_step: return shaped.tf_s();
    case Basis::piecewise_linear: return knots.end_time_s();
    case Basis::bang_coast_bang: break;
  }
  return profile.tf_s;
}

double AxisManeuver::commanded_distance() const {
  switch (basis) {
    case Basis::shaped_step: return shaped.distance;
    case Basis::piecewise_linear: return knots.integral_to(knots.end_time_s());
    case Basis::bang_coast_bang: break;
  }
  return profile.distance;
}

RateProfile AxisManeuver::to_rate_profile() const {
  switch (basis) {
    case Basis::shaped_step: return shaped.to_rate_profile();
    case Basis::piecewise_linear: return knots;
    case Basis::bang_coast_bang: break;
  }
  return profile.to_rate_profile();
}

std::vector<Basis> planned_bases(const ManeuverRequest& r) {
  if (r.basis) return {*r.basis};
  if (r.objective == Objective::residual) return {Basis::bang_coast_bang};
  return {Basis::piecewise_linear, Basis::shaped_step};
}

double ManeuverPlan::duration_s() const {
  double end = 0.0;
  for (const AxisManeuver& a : axis) {
    if (a.active) end = std::max(end, a.tf_s());
  }
  return end;
}

JointCommands ManeuverPlan::commands() const {
  JointCommands c;
  for (int a = 0; a < kAxisCount; ++a) {
    if (axis[a].active) c.axis[a] = axis[a].to_rate_profile();
  }
  return c;
}

double joint_value(const StartConfiguration& c, Axis a) {
  switch (a) {
    case Axis::slew: return c.slew_rad;
    case Axis::luff: return c.luff_rad;
    case Axis::hoist: return c.cable_m;
  }
  return 0.0;
}

double requested_distance(const ManeuverRequest& r, Axis a) {
  return joint_value(r.end, a) - joint_value(r.start, a);
}

bool axis_moves(const ManeuverRequest& r, Axis a) {
  return joint_value(r.end, a) != joint_value(r.start, a);
}

namespace {

// Saturated joint speed of an axis in the direction of `distance`, in joint units per s (the
// hoist's drum speed times the drum radius).
double saturated_speed(const CraneModel& m, Axis a, double distance) {
  const double drum = servo_saturated_joint_speed(m.actuators.of(a), distance > 0.0);
  const double per_drum_rad = a == Axis::hoist ? m.geometry.drum_radius_m : 1.0;
  return std::abs(drum) * per_drum_rad;
}

constexpr Axis kAxes[kAxisCount] = {Axis::slew, Axis::luff, Axis::hoist};

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

void check_configuration(const StartConfiguration& c, const std::string& name,
                         std::vector<RequestIssue>& out) {
  const char* axis_fields[kAxisCount] = {".slew", ".luff", ".hoist"};
  for (Axis a : kAxes) {
    if (!std::isfinite(joint_value(c, a))) {
      out.push_back({name + axis_fields[static_cast<int>(a)], "must be a finite number"});
    }
  }
  if (std::isfinite(c.luff_rad) && !(c.luff_rad > 0.0 && c.luff_rad < deg_to_rad(90.0))) {
    out.push_back({name + ".luff", format("must lie strictly between 0 and 90 deg, got %g deg",
                                          rad_to_deg(c.luff_rad))});
  }
  if (std::isfinite(c.cable_m) && !(c.cable_m > 0.0)) {
    out.push_back({name + ".hoist", format("cable length must be positive, got %g m", c.cable_m)});
  }
}

}  // namespace

double speed_limit(const ManeuverRequest& r, Axis a, double distance) {
  const bool ideal = r.model.actuators.model == ActuatorModel::ideal;
  if (ideal && r.saturation == Saturation::allowed) return std::numeric_limits<double>::infinity();
  const double fraction = r.saturation == Saturation::avoid ? kLinearRangeFraction : 1.0;
  return fraction * saturated_speed(r.model, a, distance);
}

double kinematic_lower_bound_s(const ManeuverRequest& r) {
  double bound = 0.0;
  for (Axis a : kAxes) {
    const double d = requested_distance(r, a);
    if (d != 0.0) bound = std::max(bound, std::abs(d) / speed_limit(r, a, d));
  }
  return bound;
}

double longest_period_s(const ManeuverRequest& r) {
  return pendulum_period_s(r.model.geometry, std::max(r.start.cable_m, r.end.cable_m));
}

double yardstick_speed(const ManeuverRequest& r, Axis a, double distance) {
  const double fraction = r.saturation == Saturation::avoid ? kLinearRangeFraction : 1.0;
  return fraction * saturated_speed(r.model, a, distance);
}

double yardstick_travel_s(const ManeuverRequest& r) {
  double travel = 0.0;
  for (Axis a : kAxes) {
    const double d = requested_distance(r, a);
    if (d != 0.0) travel = std::max(travel, std::abs(d) / yardstick_speed(r, a, d));
  }
  return travel;
}

double duration_yardstick_s(const ManeuverRequest& r) {
  const double travel = yardstick_travel_s(r);
  const double period = longest_period_s(r);
  return std::max(travel + 0.75 * period, 1.25 * period);
}

double second_duration_yardstick_s(const ManeuverRequest& r) {
  const double travel = yardstick_travel_s(r);
  const double period = longest_period_s(r);
  return std::max(travel + 0.4 * period, 0.5 * travel + 0.6 * period);
}

double own_time_horizon_s(const ManeuverRequest& r) {
  ManeuverRequest unbounded = r;
  unbounded.max_duration_s.reset();
  return time_horizon_s(unbounded);
}

// A servo axis ends its move with the lag of its speed in its position error
// (servo_slow_mode()), which without saturating drain spikes or a return leg only the slow mode
// drains (the plans that wait, under Saturation::avoid and where spikes miss): the time
// that takes to bring the lag left after the move within the position tolerance, on the slowest
// such axis.
double slow_mode_drain_s(const ManeuverRequest& r) {
  if (r.model.actuators.model != ActuatorModel::servo) return 0.0;
  double drain = 0.0;
  for (Axis a : {Axis::slew, Axis::luff}) {
    const double d = requested_distance(r, a);
    const ServoSlowMode mode = servo_slow_mode(r.model.actuators.of(a));
    if (d == 0.0 || mode.rate_per_s <= 0.0) continue;
    const double speed = yardstick_speed(r, a, d);
    const double lag =
        std::abs(mode.lag_s) * speed * -std::expm1(-mode.rate_per_s * std::abs(d) / speed);
    if (lag > r.position_tolerance_rad) {
      drain = std::max(drain, std::log(lag / r.position_tolerance_rad) / mode.rate_per_s);
    }
  }
  return drain;
}

double time_horizon_s(const ManeuverRequest& r) {
  if (r.max_duration_s) return *r.max_duration_s;
  const double kinematic = kinematic_lower_bound_s(r);
  double travel = kinematic;
  for (Axis a : kAxes) {
    const double d = requested_distance(r, a);
    if (d != 0.0) travel = std::max(travel, std::abs(d) / saturated_speed(r.model, a, d));
  }
  const double horizon =
      std::min(travel + 6.0 * longest_period_s(r) + slow_mode_drain_s(r), kMaxTimeHorizon_s);
  return std::max(horizon, kinematic);
}

std::vector<RequestIssue> validate(const ManeuverRequest& r) {
  std::vector<RequestIssue> out;
  check_configuration(r.start, "start", out);
  check_configuration(r.end, "end", out);
  const bool configurations_ok = out.empty();
  if (configurations_ok && !axis_moves(r, Axis::slew) && !axis_moves(r, Axis::luff) &&
      !axis_moves(r, Axis::hoist)) {
    out.push_back({"end", "equals start: there is nothing to move"});
  }

  // The servos must be able to move every axis the request moves.
  const char* actuator_fields[kAxisCount] = {"model.actuators.slew", "model.actuators.luff",
                                             "model.actuators.hoist"};
  bool speeds_ok = true;
  if (configurations_ok) {
    for (Axis a : kAxes) {
      const double d = requested_distance(r, a);
      const double v = speed_limit(r, a, d);
      if (d != 0.0 && !(v > 0.0)) {
        speeds_ok = false;
        out.push_back({actuator_fields[static_cast<int>(a)],
                       "the servo cannot move this axis in the requested direction "
                       "(its saturated speed is not positive)"});
      }
    }
  }

  if (r.max_duration_s && (!std::isfinite(*r.max_duration_s) || !(*r.max_duration_s > 0.0) ||
                           *r.max_duration_s > kMaxTimeHorizon_s)) {
    out.push_back({"options.max_duration", format("must lie in (0, %g] s, got %g",
                                                  kMaxTimeHorizon_s, *r.max_duration_s)});
  } else if (configurations_ok && speeds_ok) {
    const double bound = kinematic_lower_bound_s(r);
    if (bound > kMaxTimeHorizon_s) {
      out.push_back({"end", format("the slowest axis needs %.3f s at its speed limit, beyond the "
                                   "%g s a maneuver may last",
                                   bound, kMaxTimeHorizon_s)});
    } else if (r.max_duration_s && *r.max_duration_s < bound) {
      out.push_back({"options.max_duration",
                     format("%.3f s is below %.3f s, the time the slowest axis needs at its "
                            "speed limit: no maneuver exists",
                            *r.max_duration_s, bound)});
    }
  }
  if (r.objective == Objective::residual && r.basis && *r.basis != Basis::bang_coast_bang) {
    out.push_back({"options.basis", "the residual objective plans in bang_coast_bang only"});
  }
  if (!std::isfinite(r.residual_tolerance_pct) || !(r.residual_tolerance_pct > 0.0)) {
    out.push_back({"options.residual_tolerance_pct",
                   format("must be a positive percentage, got %g", r.residual_tolerance_pct)});
  }
  if (!std::isfinite(r.position_tolerance_rad) || !(r.position_tolerance_rad > 0.0)) {
    out.push_back({"options.position_tolerance",
                   format("must be a positive angle, got %g deg",
                          rad_to_deg(r.position_tolerance_rad))});
  }
  if (!std::isfinite(r.cable_tolerance_m) || !(r.cable_tolerance_m > 0.0)) {
    out.push_back({"options.cable_tolerance",
                   format("must be a positive length, got %g m", r.cable_tolerance_m)});
  }
  if (r.robust_cable_m) {
    const CableInterval& c = *r.robust_cable_m;
    const double hoist = r.end.cable_m - r.start.cable_m;
    if (!std::isfinite(c.lo_m) || !std::isfinite(c.hi_m) || !(c.lo_m > 0.0) ||
        !(c.hi_m > c.lo_m)) {
      out.push_back({"options.robust_cable_length",
                     format("must be [lo, hi] with 0 < lo < hi, got [%g, %g] m", c.lo_m, c.hi_m)});
    } else if (!(c.lo_m + hoist > 0.0)) {
      out.push_back({"options.robust_cable_length",
                     format("lo = %g m hoisted by %g m leaves no cable", c.lo_m, hoist)});
    }
  }
  if (!std::isfinite(r.sample_hz) || !(r.sample_hz > 0.0) || r.sample_hz > 10000.0) {
    out.push_back({"options.sample_hz", format("must lie in (0, 10000] Hz, got %g", r.sample_hz)});
  }
  return out;
}

}  // namespace swingfree
