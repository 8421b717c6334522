#include "swingfree/plan/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Measured speed this close to the saturated speed counts as saturated: the motor lag keeps a
// saturated joint a fraction of a percent below its asymptote.
constexpr double kNearSaturation = 0.995;

double lerp(double a, double b, double f) { return a + f * (b - a); }

double fraction_pct(double residual, double peak) {
  if (peak > 0.0) return 100.0 * residual / peak;
  return residual > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}
}  // namespace

MetricsSpec make_metrics_spec(const CraneModel& model, double command_end_s,
                              const StartConfiguration& end, double residual_tolerance_pct,
                              double position_tolerance_rad, double cable_tolerance_m,
                              double window_periods) {
  MetricsSpec s;
  s.command_end_s = command_end_s;
  const double period = pendulum_period_s(model.geometry, end.cable_m);
  s.window_end_s = command_end_s + window_periods * period;
  s.hold_from_s = command_end_s + period;
  s.target = {end.slew_rad, end.luff_rad, end.cable_m};
  s.tolerance = {position_tolerance_rad, position_tolerance_rad, cable_tolerance_m};
  s.residual_tolerance_pct = residual_tolerance_pct;
  return s;
}

double ManeuverMetrics::max_residual_fraction_pct() const {
  return std::max(residual_fraction_tangential_pct, residual_fraction_radial_pct);
}

bool ManeuverMetrics::any_saturated() const {
  return std::any_of(saturated.begin(), saturated.end(), [](bool b) { return b; });
}

MetricsSink::MetricsSink(const CraneModel& model, const JointCommands& commands,
                         const StartConfiguration& start, const MetricsSpec& spec)
    : model_(model),
      commands_(&commands),
      start_joint_{start.slew_rad, start.luff_rad, start.cable_m},
      spec_(spec) {
  const bool servo = model.actuators.model == ActuatorModel::servo;
  for (int a = 0; a < kAxisCount; ++a) {
    AxisWatch& w = watch_[a];
    w.servo = servo;
    w.params = model.actuators.servo[a];
    const double per_drum_rad = a == static_cast<int>(Axis::hoist) ? model.geometry.drum_radius_m
                                                                   : 1.0;
    w.joint_per_motor = per_drum_rad / w.params.gear_ratio;
    if (servo) servo_rest_position_error(w.params, &w.rest_error_rad);
    w.near_saturated_speed =
        kNearSaturation * per_drum_rad * std::abs(servo_saturated_joint_speed(w.params, true));
    w.near_saturated_speed_neg =
        kNearSaturation * per_drum_rad * std::abs(servo_saturated_joint_speed(w.params, false));
  }
  settle_candidate_s_ = kNaN;
}

void MetricsSink::continue_under(const JointCommands& commands, const MetricsSpec& spec) {
  commands_ = &commands;
  spec_ = spec;
}

bool MetricsSink::amplifier_saturated(int a, const Sample& s) const {
  // Amplifier input of seed eqs 4-7, rebuilt from the sample (the same algebra as the servo).
  const AxisWatch& w = watch_[a];
  const double motor_angle = (s.joint[a] - start_joint_[a]) / w.joint_per_motor;
  const double cmd_angle = commands_->axis[a].integral_to(s.t_s) / w.joint_per_motor;
  const double error = w.rest_error_rad + cmd_angle - motor_angle;
  const double v_in = (w.params.kp_V_s_per_rad + w.params.kf_V_s_per_rad) * s.cmd_rate[a] /
                          w.joint_per_motor -
                      w.params.kp_V_s_per_rad * s.joint_rate[a] / w.joint_per_motor +
                      w.params.ki_V_per_rad * error;
  return v_in >= w.params.v_max_V || v_in <= w.params.v_min_V;
}

void MetricsSink::swing_from_rest(const Sample& s, double* e1, double* e2) const {
  const SwingState rest = rest_swing(model_.geometry, model_.effects, s.joint[0]);
  *e1 = s.swing_tangential_rad - rest.tangential_rad;
  *e2 = s.swing_radial_rad - rest.radial_rad;
}

bool MetricsSink::on_sample(const Sample& s) {
  if (window_closed_) return false;
  double e1 = 0.0, e2 = 0.0;
  swing_from_rest(s, &e1, &e2);

  // Rates and saturation over the whole run.
  for (int a = 0; a < kAxisCount; ++a) {
    m_.peak_command_rate[a] = std::max(m_.peak_command_rate[a], std::abs(s.cmd_rate[a]));
    m_.peak_joint_rate[a] = std::max(m_.peak_joint_rate[a], std::abs(s.joint_rate[a]));
    const AxisWatch& w = watch_[a];
    const double near = s.joint_rate[a] >= 0.0 ? w.near_saturated_speed
                                               : w.near_saturated_speed_neg;
    if (std::abs(s.joint_rate[a]) >= near || (w.servo && amplifier_saturated(a, s))) {
      m_.saturated[a] = true;
    }
  }

  const double tf = spec_.command_end_s, we = spec_.window_end_s;
  if (s.t_s <= tf) {
    m_.peak_swing_tangential_rad = std::max(m_.peak_swing_tangential_rad, std::abs(e1));
    m_.peak_swing_radial_rad = std::max(m_.peak_swing_radial_rad, std::abs(e2));
  } else if (s.t_s <= we) {
    m_.residual_amplitude_tangential_rad =
        std::max(m_.residual_amplitude_tangential_rad, std::abs(e1));
    m_.residual_amplitude_radial_rad = std::max(m_.residual_amplitude_radial_rad, std::abs(e2));
    // Settling: within tolerance of the peaks (final once t > tf) and of every target.
    const double allowed = spec_.residual_tolerance_pct / 100.0 *
                           std::max({m_.peak_swing_tangential_rad, m_.peak_swing_radial_rad,
                                     kResidualReferenceFloor_rad});
    bool settled = std::abs(e1) <= allowed && std::abs(e2) <= allowed;
    for (int a = 0; a < kAxisCount; ++a) {
      const double error = std::abs(s.joint[a] - spec_.target[a]);
      settled = settled && error <= spec_.tolerance[a];
      if (s.t_s >= spec_.hold_from_s) {
        m_.held_joint_error[a] = std::max(m_.held_joint_error[a], error);
      }
    }
    if (!settled) {
      settle_candidate_s_ = kNaN;
    } else if (std::isnan(settle_candidate_s_)) {
      settle_candidate_s_ = s.t_s;
    }
  }

  // Γ: the part of [prev, now] inside [tf, we], with e linear between samples.
  const double e = std::hypot(e1, e2);
  if (have_prev_ && s.t_s > prev_.t_s) {
    const double e_prev = std::hypot(prev_e1_, prev_e2_);
    const double span = s.t_s - prev_.t_s;
    const double a = std::max(prev_.t_s, tf), b = std::min(s.t_s, we);
    if (b > a) {
      const double ea = lerp(e_prev, e, (a - prev_.t_s) / span);
      const double eb = lerp(e_prev, e, (b - prev_.t_s) / span);
      m_.residual_cost_rad_s += 0.5 * (ea + eb) * (b - a);
    }
    // Final joint error at the window end, interpolated.
    if (prev_.t_s < we && s.t_s >= we) {
      const double f = (we - prev_.t_s) / span;
      for (int k = 0; k < kAxisCount; ++k) {
        m_.final_joint_error[k] = lerp(prev_.joint[k], s.joint[k], f) - spec_.target[k];
      }
      window_closed_ = true;
      m_.completed = true;
    }
  } else if (!have_prev_ && s.t_s >= we) {
    for (int k = 0; k < kAxisCount; ++k) m_.final_joint_error[k] = s.joint[k] - spec_.target[k];
    window_closed_ = true;
    m_.completed = true;
  }
  have_prev_ = true;
  prev_ = s;
  prev_e1_ = e1;
  prev_e2_ = e2;
  return !window_closed_;
}

ManeuverMetrics MetricsSink::result() const {
  ManeuverMetrics out = m_;
  out.residual_fraction_tangential_pct =
      fraction_pct(out.residual_amplitude_tangential_rad, out.peak_swing_tangential_rad);
  out.residual_fraction_radial_pct =
      fraction_pct(out.residual_amplitude_radial_rad, out.peak_swing_radial_rad);
  out.residual_of_peak_pct =
      100.0 * std::max(out.residual_amplitude_tangential_rad, out.residual_amplitude_radial_rad) /
      std::max({out.peak_swing_tangential_rad, out.peak_swing_radial_rad,
                kResidualReferenceFloor_rad});
  out.settle_time_s = settle_candidate_s_;
  return out;
}

namespace {
// Forwards samples to a MetricsSink and ends the run once the stop rule decides it.
class StoppableMetricsSink final : public SampleSink {
 public:
  StoppableMetricsSink(MetricsSink& inner, double command_end_s, const MetricsStop& stop)
      : inner_(inner), command_end_s_(command_end_s), stop_(stop) {}
  bool on_sample(const Sample& s) override {
    if (!inner_.on_sample(s)) return false;
    return s.t_s <= command_end_s_ || !stop_(inner_.result());
  }

 private:
  MetricsSink& inner_;
  double command_end_s_;
  const MetricsStop& stop_;
};
}  // namespace

ManeuverMetrics evaluate_maneuver(const CraneModel& model, const JointCommands& commands,
                                  const StartConfiguration& start, const MetricsSpec& spec,
                                  double sample_hz, const MetricsStop& stop,
                                  double max_step_s) {
  MetricsSink sink(model, commands, start, spec);
  SimulationOptions options;
  options.sample_hz = sample_hz;
  options.max_step_s = max_step_s;
  options.duration_s = spec.window_end_s + 1.0 / sample_hz;
  if (stop) {
    StoppableMetricsSink stoppable(sink, spec.command_end_s, stop);
    simulate(model, commands, start, options, stoppable);
  } else {
    simulate(model, commands, start, options, sink);
  }
  return sink.result();
}

}  // namespace swingfree
