#include "swingfree/plan/plan_evaluation.hpp"

#include <cmath>
#include <cstddef>

namespace swingfree {

ManeuverMetrics evaluate_plan_at_cable(const ManeuverRequest& r, const ManeuverPlan& plan,
                                       const CraneModel& model, double start_cable_m,
                                       const MetricsStop& stop, double window_periods) {
  StartConfiguration start = r.start, end = r.end;
  start.cable_m = start_cable_m;
  end.cable_m = r.end.cable_m + (start_cable_m - r.start.cable_m);
  const MetricsSpec spec =
      make_metrics_spec(model, plan.duration_s(), end, r.residual_tolerance_pct,
                        r.position_tolerance_rad, r.cable_tolerance_m, window_periods);
  return evaluate_maneuver(model, plan.commands(), start, spec, r.sample_hz, stop);
}

ManeuverMetrics evaluate_plan(const ManeuverRequest& r, const ManeuverPlan& plan,
                              const CraneModel& model) {
  return evaluate_plan_at_cable(r, plan, model, r.start.cable_m);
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
