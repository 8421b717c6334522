// Flying a maneuver plan in simulation: its metrics on a model, over the robust option's cable
// lengths, and its command history on a sample grid.
#pragma once

#include <string>
#include <vector>

#include "swingfree/plan/maneuver.hpp"
#include "swingfree/plan/metrics.hpp"

namespace swingfree {

// Metrics of the plan flown on `model` from the request's start, with the start cable length
// replaced by start_cable_m and the end cable length moved by the same amount (the hoist distance
// is kept). With `stop`, the run may end early (evaluate_maneuver). window_periods: the residual
// window's length (make_metrics_spec). The residual objective's runs take a 5 ms step, the
// others the simulator's default.
ManeuverMetrics evaluate_plan_at_cable(const ManeuverRequest& r, const ManeuverPlan& plan,
                                       const CraneModel& model, double start_cable_m,
                                       const MetricsStop& stop = {},
                                       double window_periods = kResidualWindowPeriods);

// Metrics of the plan flown on `model` from the request's start, at the request's cable lengths.
ManeuverMetrics evaluate_plan(const ManeuverRequest& r, const ManeuverPlan& plan,
                              const CraneModel& model);

// The min_time tolerances that metrics of a run at start cable length start_cable_m miss, one
// sentence each naming the quantity, its value and its tolerance in user units, e.g.
// "held_joint_error.slew: 0.142 deg > 0.1 deg". The residual swing is bounded relative to the
// larger swing peak (ManeuverMetrics::residual_of_peak_pct), every joint's held and final error
// by its tolerance. Empty: the run meets them all.
std::vector<std::string> tolerance_violations(const ManeuverRequest& r, const ManeuverMetrics& m,
                                              double start_cable_m);

// The start cable lengths a request is optimized over: lo, mid and hi of its robust interval, or
// just the start cable length.
std::vector<double> design_cable_lengths(const ManeuverRequest& r);

// The plan's joint-rate commands sampled at t = k / sample_hz from 0 up to the first sample at or
// after the plan's end (whose rates are zero): the run-log command convention.
struct CommandHistory {
  double sample_hz{100.0};
  std::vector<double> t_s;
  std::vector<double> slew_rate_rad_s;
  std::vector<double> luff_rate_rad_s;
  std::vector<double> hoist_rate_m_s;
};
CommandHistory sample_commands(const ManeuverPlan& plan, double sample_hz);

}  // namespace swingfree
