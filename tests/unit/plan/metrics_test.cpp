// Metrics against closed forms: Γ of a freely swinging pendulum, the servo's dead-zone stop,
// saturation at the saturated speed, settling of a swing-free move, and a sink that goes on
// with another plan.
#include "swingfree/plan/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/forkable_run.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

StartConfiguration at(double slew_deg, double luff_deg, double cable_m) {
  return {deg_to_rad(slew_deg), deg_to_rad(luff_deg), cable_m};
}

JointCommands slew_command(const BangCoastBang& b) {
  JointCommands c;
  c.of(Axis::slew) = b.to_rate_profile();
  return c;
}

TEST(Metrics, ResidualCostOfAFreePendulumIsItsMeanAmplitudeTimesTheWindow) {
  // No command, a small initial tangential swing θ0: e = θ0 |cos ωt|, so over n periods
  // Γ = θ0 · nT · 2/π; the residual fraction is 100 % and the peak is θ0. A shorter (screening)
  // window of 1.5 periods already sees the full amplitude: it is constant without damping.
  CraneModel model = paper_ideal_model();
  const double theta0 = 0.01;
  model.effects.initial_swing_tangential_rad = theta0;
  const StartConfiguration start = at(0, 45, 1.0);
  const double period = pendulum_period_s(model.geometry, 1.0);
  for (double periods : {kResidualWindowPeriods, 1.5}) {
    SCOPED_TRACE(periods);
    const MetricsSpec spec =
        make_metrics_spec(model, 0.0, start, 1.0, deg_to_rad(0.1), 0.002, periods);
    EXPECT_NEAR(spec.window_end_s, periods * period, 1e-12);
    EXPECT_NEAR(spec.hold_from_s, period, 1e-12);
    const ManeuverMetrics m = evaluate_maneuver(model, JointCommands{}, start, spec, 200.0);
    ASSERT_TRUE(m.completed);
    EXPECT_NEAR(m.residual_cost_rad_s, theta0 * periods * period * 2.0 / kPi,
                2e-3 * theta0 * 4.0 * period);
    EXPECT_NEAR(m.peak_swing_tangential_rad, theta0, 1e-12);
    EXPECT_NEAR(m.residual_fraction_tangential_pct, 100.0, 0.1);
    EXPECT_NEAR(m.residual_amplitude_tangential_rad, theta0, 1e-5);
    EXPECT_TRUE(std::isnan(m.settle_time_s));  // it never stops swinging
    EXPECT_FALSE(m.any_saturated());
  }
}

TEST(Metrics, SlewServoStopsShortByItsDeadZone) {
  // A slow 10 deg slew: the servo never saturates and the motor stops once the voltage enters
  // the dead-zone, |ki e + Vb| <= Vdz: short of the command by at most (Vdz - Vb) / (ki N)
  // = 1.36 deg and at least (-Vdz - Vb) / (ki N) = -0.04 deg.
  const CraneModel model = paper_servo_model();
  const ServoParams& p = model.actuators.of(Axis::slew);
  const StartConfiguration start = at(0, 45, 1.0), end = at(10, 45, 1.0);
  const BangCoastBang b{2.0, 2.0, 6.0, deg_to_rad(10.0)};
  const MetricsSpec spec = make_metrics_spec(model, b.tf_s, end, 1.0, deg_to_rad(0.1), 0.002);
  const ManeuverMetrics m = evaluate_maneuver(model, slew_command(b), start, spec, 100.0);
  ASSERT_TRUE(m.completed);
  const double short_rad = (p.v_deadzone_V - p.v_bias_V) / (p.ki_V_per_rad * p.gear_ratio);
  const double over_rad = (-p.v_deadzone_V - p.v_bias_V) / (p.ki_V_per_rad * p.gear_ratio);
  EXPECT_GE(m.final_joint_error[0], -short_rad);
  EXPECT_LE(m.final_joint_error[0], -over_rad);
  EXPECT_LT(m.final_joint_error[0], -deg_to_rad(0.1));  // visibly short of the request
  EXPECT_NEAR(m.final_joint_error[1], 0.0, 1e-3);
  EXPECT_FALSE(m.saturated[0]);
  EXPECT_NEAR(m.peak_command_rate[0], b.peak_rate(), 1e-12);
}

TEST(Metrics, FastSlewSaturatesAtTheSaturatedSpeed) {
  const CraneModel model = paper_servo_model();
  const double v_sat = servo_saturated_joint_speed(model.actuators.of(Axis::slew), true);
  const StartConfiguration start = at(0, 45, 1.0), end = at(60, 45, 1.0);
  const BangCoastBang b{0.5, 0.5, 3.5, deg_to_rad(60.0)};  // peak 20 deg/s
  const MetricsSpec spec = make_metrics_spec(model, b.tf_s, end, 1.0, deg_to_rad(0.1), 0.002);
  const ManeuverMetrics m = evaluate_maneuver(model, slew_command(b), start, spec, 100.0);
  ASSERT_TRUE(m.completed);
  EXPECT_TRUE(m.saturated[0]);
  EXPECT_FALSE(m.saturated[1]);
  EXPECT_NEAR(m.peak_joint_rate[0], v_sat, 0.01 * v_sat);
  // The same command on ideal actuators would exceed the servo's speed: flagged too.
  const ManeuverMetrics ideal =
      evaluate_maneuver(paper_ideal_model(), slew_command(b), start, spec, 100.0);
  EXPECT_TRUE(ideal.saturated[0]);
  EXPECT_NEAR(ideal.final_joint_error[0], 0.0, 1e-9);
}

TEST(Metrics, OneSwingPeriodPulsesSettleWhenTheCommandEnds) {
  // Linear pendulum theory: acceleration pulses one full period long leave no residual swing.
  // Small slew on ideal actuators: the swing after tf stays below 1 % of its peak, the joint is
  // exactly there, so the maneuver has settled at the first sample after tf.
  const CraneModel model = paper_ideal_model();
  const double period = pendulum_period_s(model.geometry, 1.0);
  const StartConfiguration start = at(0, 45, 1.0), end = at(1, 45, 1.0);
  const BangCoastBang b{period, period, 2.5 * period, deg_to_rad(1.0)};
  const MetricsSpec spec = make_metrics_spec(model, b.tf_s, end, 1.0, deg_to_rad(0.1), 0.002);
  const ManeuverMetrics m = evaluate_maneuver(model, slew_command(b), start, spec, 100.0);
  ASSERT_TRUE(m.completed);
  EXPECT_LT(m.residual_fraction_tangential_pct, 1.0);
  // The radial swing of a pure slew is second order (centrifugal): tiny next to the tangential.
  EXPECT_LT(m.residual_amplitude_radial_rad, 0.01 * m.peak_swing_tangential_rad);
  EXPECT_GT(m.settle_time_s, b.tf_s);
  EXPECT_LE(m.settle_time_s, b.tf_s + 0.01 + 1e-9);
  // Half-period pulses whose starts are 1.75 periods apart leave the two pulses' swings out of
  // phase: far from swing-free.
  const BangCoastBang half{0.5 * period, 0.5 * period, 2.25 * period, deg_to_rad(1.0)};
  const MetricsSpec spec_half =
      make_metrics_spec(model, half.tf_s, end, 1.0, deg_to_rad(0.1), 0.002);
  const ManeuverMetrics bad = evaluate_maneuver(model, slew_command(half), start, spec_half, 100.0);
  EXPECT_GT(bad.residual_fraction_tangential_pct, 50.0);
  EXPECT_GT(bad.residual_cost_rad_s, 100.0 * m.residual_cost_rad_s);
}

TEST(Metrics, SinkStopsTheRunAtTheWindowEnd) {
  // The sink asks the simulation to stop once it has the sample past the window end.
  const CraneModel model = paper_ideal_model();
  const StartConfiguration start = at(0, 45, 1.0), end = at(2, 45, 1.0);
  const BangCoastBang b{1.0, 1.0, 3.0, deg_to_rad(2.0)};
  const JointCommands c = slew_command(b);
  const MetricsSpec spec = make_metrics_spec(model, b.tf_s, end, 1.0, deg_to_rad(0.1), 0.002);
  MetricsSink sink(model, c, start, spec);
  SimulationOptions o;
  o.duration_s = spec.window_end_s + 5.0;
  o.sample_hz = 100.0;
  EXPECT_EQ(simulate(model, c, start, o, sink), SimulationStatus::stopped);
  EXPECT_TRUE(sink.result().completed);
}

TEST(Metrics, StopRuleEndsTheRunOnceItDecidesWithLowerBoundsSoFar) {
  // The free pendulum again: Γ grows by about θ0 · 2/π per second. A rule that stops once Γ
  // exceeds half its full-window value ends the run halfway, with every running figure a lower
  // bound of the full run's; it is never asked before tf.
  CraneModel model = paper_ideal_model();
  model.effects.initial_swing_tangential_rad = 0.01;
  const StartConfiguration start = at(0, 45, 1.0);
  const BangCoastBang b{1.0, 1.0, 3.0, deg_to_rad(2.0)};
  const JointCommands c = slew_command(b);
  const MetricsSpec spec = make_metrics_spec(model, b.tf_s, at(2, 45, 1.0), 1.0,
                                             deg_to_rad(0.1), 0.002);
  const ManeuverMetrics full = evaluate_maneuver(model, c, start, spec, 100.0);
  ASSERT_TRUE(full.completed);
  int asked = 0;
  const ManeuverMetrics cut =
      evaluate_maneuver(model, c, start, spec, 100.0, [&](const ManeuverMetrics& so_far) {
        ++asked;
        return so_far.residual_cost_rad_s > 0.5 * full.residual_cost_rad_s;
      });
  EXPECT_FALSE(cut.completed);
  EXPECT_GT(cut.residual_cost_rad_s, 0.5 * full.residual_cost_rad_s);
  EXPECT_LT(cut.residual_cost_rad_s, 0.6 * full.residual_cost_rad_s);
  // Asked about half of the window's samples: from tf on (asking from t = 0 would add 300).
  const double window_samples = (spec.window_end_s - spec.command_end_s) * 100.0;
  EXPECT_NEAR(asked, 0.5 * window_samples, 0.1 * window_samples);
  EXPECT_EQ(cut.peak_swing_tangential_rad, full.peak_swing_tangential_rad);
  EXPECT_LE(cut.residual_amplitude_tangential_rad, full.residual_amplitude_tangential_rad);
  EXPECT_LE(cut.held_joint_error[0], full.held_joint_error[0]);
}

TEST(Metrics, ASinkCopiedBeforeTheFirstChangeGoesOnAsTheChangedPlansOwnSink) {
  // Two slews at 10 deg/s that agree up to 3 s: the second coasts 0.5 s longer. A copy of the
  // first plan's run and sink at 1.5 s, continued under the second plan, must give the metrics
  // of the second plan flown from the start, to the bit, although its tf and window differ.
  const CraneModel model = paper_servo_model();
  const StartConfiguration start = at(0, 45, 1.0);
  const double rate = deg_to_rad(10.0);
  JointCommands a, b;
  a.of(Axis::slew) = RateProfile({0.0, 1.0, 3.0, 4.0}, {0.0, rate, rate, 0.0});
  b.of(Axis::slew) = RateProfile({0.0, 1.0, 3.5, 4.5}, {0.0, rate, rate, 0.0});
  ASSERT_DOUBLE_EQ(first_difference_s(a, b), 3.0);
  const auto spec_of = [&](double tf_s, double slew_deg) {
    return make_metrics_spec(model, tf_s, at(slew_deg, 45, 1.0), 1.0, deg_to_rad(0.1), 0.002);
  };
  const MetricsSpec spec_a = spec_of(4.0, 30.0), spec_b = spec_of(4.5, 35.0);
  ASSERT_NE(spec_a.window_end_s, spec_b.window_end_s);
  const double hz = 100.0;
  ForkableRun run(model, start, hz);
  MetricsSink sink(model, a, start, spec_a);
  ASSERT_EQ(run.run_to(a, 150, false, sink), SimulationStatus::completed);
  ForkableRun forked_run(run);
  MetricsSink forked(sink);
  forked.continue_under(b, spec_b);
  SimulationOptions to_window_end;  // evaluate_maneuver's run
  to_window_end.sample_hz = hz;
  to_window_end.duration_s = spec_b.window_end_s + 1.0 / hz;
  forked_run.run_to(b, last_sample_index(to_window_end), true, forked);
  const ManeuverMetrics m = forked.result();
  const ManeuverMetrics fresh = evaluate_maneuver(model, b, start, spec_b, hz);
  ASSERT_TRUE(m.completed);
  EXPECT_EQ(m.residual_cost_rad_s, fresh.residual_cost_rad_s);
  EXPECT_EQ(m.peak_swing_tangential_rad, fresh.peak_swing_tangential_rad);
  EXPECT_EQ(m.residual_of_peak_pct, fresh.residual_of_peak_pct);
  EXPECT_EQ(m.final_joint_error, fresh.final_joint_error);
  EXPECT_EQ(m.held_joint_error, fresh.held_joint_error);
  EXPECT_EQ(m.saturated, fresh.saturated);
  EXPECT_TRUE(m.settle_time_s == fresh.settle_time_s ||
              (std::isnan(m.settle_time_s) && std::isnan(fresh.settle_time_s)));
  // The first plan's own metrics differ: the comparison is not between equal plans.
  EXPECT_NE(evaluate_maneuver(model, a, start, spec_a, hz).residual_cost_rad_s,
            fresh.residual_cost_rad_s);
}

}  // namespace
}  // namespace swingfree
