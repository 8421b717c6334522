#include "swingfree/api/maneuver_result_json.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>

#include "swingfree/api/maneuver_json.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::api {

namespace {

using nlohmann::json;

constexpr std::array<Axis, kAxisCount> kAxes = {Axis::slew, Axis::luff, Axis::hoist};

bool is_hoist(Axis a) { return a == Axis::hoist; }

// A joint quantity in user units: deg for slew and luff, m for the hoist (rates likewise per s).
double to_user(Axis a, double core_value) {
  return is_hoist(a) ? core_value : rad_to_deg(core_value);
}

// JSON has no NaN or infinity: a quantity that does not exist is null.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// {"slew_deg": ..., "luff_deg": ..., "hoist_m": ...}; rate_suffix "_s" makes them rates.
json per_axis(const std::array<double, kAxisCount>& core_values, const char* rate_suffix) {
  json out = json::object();
  for (Axis a : kAxes) {
    const std::string key = std::string(axis_name(a)) + (is_hoist(a) ? "_m" : "_deg") + rate_suffix;
    out[key] = finite_or_null(to_user(a, core_values[static_cast<int>(a)]));
  }
  return out;
}

json axis_to_json(Axis a, const AxisManeuver& m) {
  if (!m.active) return nullptr;
  const char* unit = is_hoist(a) ? "_m" : "_deg";
  json out;
  if (m.basis == Basis::shaped_step) {
    const ShapedStep& s = m.shaped;
    out = {{"speed" + std::string(unit) + "_s", to_user(a, s.speed)},
           {"first_level", s.first_level},
           {"first_s", s.first_s},
           {"last_level", s.last_level},
           {"last_s", s.last_s},
           {"ramp_s", s.ramp_s},
           {"hold_s", s.hold_s},
           {"tf_s", s.tf_s()},
           {std::string("peak_rate") + unit + "_s",
            to_user(a, s.speed * std::max({1.0, s.first_level, s.last_level}))}};
  } else if (m.basis == Basis::piecewise_linear) {
    json rates = json::array();
    double peak = 0.0;
    for (double v : m.knots.knot_rates()) {
      rates.push_back(to_user(a, v));
      peak = std::max(peak, std::abs(v));
    }
    out = {{"knot_times_s", m.knots.knot_times_s()},
           {std::string("knot_rates") + unit + "_s", std::move(rates)},
           {"tf_s", m.tf_s()},
           {std::string("peak_rate") + unit + "_s", to_user(a, peak)}};
  } else {
    const BangCoastBang& p = m.profile;
    out = {{"tp1_s", p.tp1_s},
           {"tp2_s", p.tp2_s},
           {"tf_s", p.tf_s},
           {"coast_s", p.coast_s()},
           {std::string("peak_rate") + unit + "_s", to_user(a, p.peak_rate())}};
  }
  out["basis"] = basis_name(m.basis);
  out[std::string("commanded_distance") + unit] = to_user(a, m.commanded_distance());
  out[std::string("requested_distance") + unit] = to_user(a, m.requested_distance);
  return out;
}

json rates_to_json(Axis a, std::span<const double> core_rates) {
  json out = json::array();
  for (double v : core_rates) out.push_back(to_user(a, v));
  return out;
}

json commands_to_json(const CommandHistory& h) {
  return {{"sample_hz", h.sample_hz},
          {"t", h.t_s},
          {"slew_rate", rates_to_json(Axis::slew, h.slew_rate_rad_s)},
          {"luff_rate", rates_to_json(Axis::luff, h.luff_rate_rad_s)},
          {"hoist_rate", rates_to_json(Axis::hoist, h.hoist_rate_m_s)}};
}

json solver_to_json(const SolverInfo& s) {
  return {{"version", s.version},
          {"algorithm", s.global_algorithm + ", then " + s.local_algorithm},
          {"stop_reason", s.stop_reason},
          {"evaluations", s.evaluations},
          {"wall_time_s", s.wall_time_s},
          {"feasible", s.feasible},
          {"violations", s.violations},
          {"cancelled", s.cancelled}};
}

json robust_to_json(const std::optional<RobustSummary>& robust) {
  if (!robust) return nullptr;
  return {{"cable_lengths_m", robust->cable_lengths_m},
          {"worst_residual_fraction_pct", robust->worst_residual_fraction_pct},
          {"worst_residual_cost_deg_s", rad_to_deg(robust->worst_residual_cost_rad_s)}};
}

}  // namespace

json maneuver_metrics_to_json(const ManeuverMetrics& m) {
  json saturated = json::object();
  for (Axis a : kAxes) saturated[axis_name(a)] = m.saturated[static_cast<int>(a)];
  return {
      {"completed", m.completed},
      {"residual_cost_deg_s", finite_or_null(rad_to_deg(m.residual_cost_rad_s))},
      {"residual_fraction_tangential_pct", finite_or_null(m.residual_fraction_tangential_pct)},
      {"residual_fraction_radial_pct", finite_or_null(m.residual_fraction_radial_pct)},
      {"residual_of_peak_pct", finite_or_null(m.residual_of_peak_pct)},
      {"residual_amplitude_tangential_deg",
       finite_or_null(rad_to_deg(m.residual_amplitude_tangential_rad))},
      {"residual_amplitude_radial_deg",
       finite_or_null(rad_to_deg(m.residual_amplitude_radial_rad))},
      {"peak_swing_tangential_deg", finite_or_null(rad_to_deg(m.peak_swing_tangential_rad))},
      {"peak_swing_radial_deg", finite_or_null(rad_to_deg(m.peak_swing_radial_rad))},
      {"final_joint_error", per_axis(m.final_joint_error, "")},
      {"held_joint_error", per_axis(m.held_joint_error, "")},
      {"peak_command_rate", per_axis(m.peak_command_rate, "_s")},
      {"peak_joint_rate", per_axis(m.peak_joint_rate, "_s")},
      {"saturated", std::move(saturated)},
      {"settle_time_s", finite_or_null(m.settle_time_s)},
  };
}

json maneuver_result_to_json(const ManeuverRequest& request, const ManeuverResult& result) {
  json axes = json::object();
  for (Axis a : kAxes) axes[axis_name(a)] = axis_to_json(a, result.plan.of(a));
  return {{"request", maneuver_request_to_json(request)},
          {"duration_s", result.duration_s},
          {"duration_yardstick_s", duration_yardstick_s(request)},
          {"reference_duration_s", result.reference_duration_s},
          {"axes", std::move(axes)},
          {"metrics",
           {{"model", maneuver_metrics_to_json(result.metrics_model)},
            {"servo", maneuver_metrics_to_json(result.metrics_servo)}}},
          {"robust", robust_to_json(result.robust)},
          {"commands", commands_to_json(result.commands)},
          {"solver", solver_to_json(result.solver)}};
}

}  // namespace swingfree::api
