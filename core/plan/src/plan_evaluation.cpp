#include "swingfree/plan/plan_evaluation.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>

#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {

namespace {

// Γ's optima, what the residual objective minimizes, are about 1e-6 rad s deep; the default
// 10 ms step's swing error on the ideal paper maneuver (8.8e-7 deg, convergence_test) is up to a
// tenth of that and steered the polish between near-equal optima. Its flights step 5 ms (a
// sixteenth of that error; the servos' sub-steps stay the same).
constexpr double kResidualObjectiveStep_s = 0.005;

}  // namespace

ManeuverMetrics evaluate_plan_at_cable(const ManeuverRequest& r, const ManeuverPlan& plan,
                                       const CraneModel& model, double start_cable_m,
                                       const MetricsStop& stop, double window_periods) {
  StartConfiguration start = r.start, end = r.end;
  start.cable_m = start_cable_m;
  end.cable_m = r.end.cable_m + (start_cable_m - r.start.cable_m);
  MetricsSpec spec =
      make_metrics_spec(model, plan.duration_s(), end, r.residual_tolerance_pct,
                        r.position_tolerance_rad, r.cable_tolerance_m, window_periods);
  // Joints hold their targets from one slowest swing period after tf on.
  spec.hold_from_s =
      spec.command_end_s +
      pendulum_period_s(model.geometry, std::max(start.cable_m, end.cable_m));
  const double step_s = r.objective == Objective::residual ? kResidualObjectiveStep_s
                                                            : SimulationOptions{}.max_step_s;
  return evaluate_maneuver(model, plan.commands(), start, spec, r.sample_hz, stop, step_s);
}

ManeuverMetrics evaluate_plan(const ManeuverRequest& r, const ManeuverPlan& plan,
                              const CraneModel& model) {
  return evaluate_plan_at_cable(r, plan, model, r.start.cable_m);
}

std::vector<std::string> tolerance_violations(const ManeuverRequest& r, const ManeuverMetrics& m,
                                              double start_cable_m) {
  std::vector<std::string> out;
  char where[64] = "";
  if (r.robust_cable_m) std::snprintf(where, sizeof where, " (start cable %.3f m)", start_cable_m);
  char buf[200];
  if (!m.completed) {
    std::snprintf(buf, sizeof buf, "simulation%s: did not complete the residual window", where);
    out.emplace_back(buf);
    return out;
  }
  if (!(m.residual_of_peak_pct <= r.residual_tolerance_pct)) {
    std::snprintf(buf, sizeof buf, "residual_swing%s: %.3g %% of the swing peak > %g %%", where,
                  m.residual_of_peak_pct, r.residual_tolerance_pct);
    out.emplace_back(buf);
  }
  for (int a = 0; a < kAxisCount; ++a) {
    const bool hoist = a == static_cast<int>(Axis::hoist);
    const double tol = hoist ? r.cable_tolerance_m : r.position_tolerance_rad;
    const double to_user = hoist ? 1.0 : rad_to_deg(1.0);
    const char* unit = hoist ? "m" : "deg";
    const char* name = axis_name(static_cast<Axis>(a));
    if (!(m.held_joint_error[a] <= tol)) {
      std::snprintf(buf, sizeof buf, "held_joint_error.%s%s: %.3g %s > %g %s", name, where,
                    m.held_joint_error[a] * to_user, unit, tol * to_user, unit);
      out.emplace_back(buf);
    }
    if (!(std::abs(m.final_joint_error[a]) <= tol)) {
      std::snprintf(buf, sizeof buf, "final_joint_error.%s%s: %.3g %s > %g %s", name, where,
                    m.final_joint_error[a] * to_user, unit, tol * to_user, unit);
      out.emplace_back(buf);
    }
  }
  return out;
}

std::vector<double> design_cable_lengths(const ManeuverRequest& r) {
  if (!r.robust_cable_m) return {r.start.cable_m};
  const CableInterval& c = *r.robust_cable_m;
  return {c.lo_m, 0.5 * (c.lo_m + c.hi_m), c.hi_m};
}

CommandHistory sample_commands(const ManeuverPlan& plan, double sample_hz) {
  const JointCommands commands = plan.commands();
  const std::size_t n =
      static_cast<std::size_t>(std::ceil(plan.duration_s() * sample_hz - 1e-9)) + 1;
  CommandHistory h;
  h.sample_hz = sample_hz;
  h.t_s.reserve(n);
  h.slew_rate_rad_s.reserve(n);
  h.luff_rate_rad_s.reserve(n);
  h.hoist_rate_m_s.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / sample_hz;
    h.t_s.push_back(t);
    h.slew_rate_rad_s.push_back(commands.of(Axis::slew).rate_at(t));
    h.luff_rate_rad_s.push_back(commands.of(Axis::luff).rate_at(t));
    h.hoist_rate_m_s.push_back(commands.of(Axis::hoist).rate_at(t));
  }
  return h;
}

}  // namespace swingfree
