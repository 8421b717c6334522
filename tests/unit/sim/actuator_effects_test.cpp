// The per-axis drive-chain effects (crane_model.hpp, AxisEffects) against their closed forms,
// mostly on ideal actuators where the joint motion without the effect is known exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "swingfree/sim/servo.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

constexpr int kSlew = static_cast<int>(Axis::slew);

// A constant slew-rate command from t = 0 to t_end.
JointCommands constant_slew_rate(double rate_rad_s, double t_end_s) {
  JointCommands c;
  c.of(Axis::slew) = RateProfile({0.0, t_end_s}, {rate_rad_s, rate_rad_s});
  return c;
}

RunLog run(const CraneModel& model, const JointCommands& commands, double duration_s) {
  SimulationOptions o;
  o.duration_s = duration_s;
  return simulate_run(model, commands, test::paper_start(), o);
}

TEST(ActuatorEffects, TransportDelayShiftsTheJointMotionByTheDelay) {
  CraneModel model = paper_servo_model();
  const JointCommands commands = test::paper_table6_servo_commands();
  const RunLog plain = run(model, commands, 8.0);
  model.effects.of(Axis::slew).transport_delay_s = 0.25;
  model.effects.of(Axis::luff).transport_delay_s = 0.25;
  const RunLog delayed = run(model, commands, 8.0);
  // 0.25 s is 25 samples at 100 Hz.
  for (std::size_t k = 25; k < delayed.samples.size(); ++k) {
    ASSERT_NEAR(delayed.samples[k].joint[kSlew], plain.samples[k - 25].joint[kSlew], 1e-9) << k;
  }
  EXPECT_DOUBLE_EQ(delayed.samples[20].joint[kSlew], 0.0);
  // The commanded rates in the log are the operator's, not the delayed ones.
  EXPECT_DOUBLE_EQ(delayed.samples[100].cmd_rate[kSlew], plain.samples[100].cmd_rate[kSlew]);
}

TEST(ActuatorEffects, DeadbandBiasAndLimitShapeTheIdealJointRate) {
  const double cmd = deg_to_rad(10.0);
  struct Case {
    double deadband, bias, rate_max, expected;
  };
  const Case cases[] = {{deg_to_rad(2.0), 0.0, 1e300, deg_to_rad(8.0)},
                        {0.0, deg_to_rad(0.5), 1e300, deg_to_rad(10.5)},
                        {0.0, 0.0, deg_to_rad(6.0), deg_to_rad(6.0)},
                        {deg_to_rad(12.0), 0.0, 1e300, 0.0}};
  for (const Case& c : cases) {
    CraneModel model = paper_ideal_model();
    AxisEffects& e = model.effects.of(Axis::slew);
    e.deadband = c.deadband;
    e.rate_bias = c.bias;
    e.rate_max = c.rate_max;
    const RunLog log = run(model, constant_slew_rate(cmd, 2.0), 1.0);
    EXPECT_NEAR(log.samples[50].joint_rate[kSlew], c.expected, 1e-12);
    EXPECT_NEAR(log.samples[100].joint[kSlew], c.expected * 1.0, 1e-9);
  }
}

TEST(ActuatorEffects, LagGivesTheFirstOrderStepResponse) {
  CraneModel model = paper_ideal_model();
  const double tau_s = 0.3, cmd = deg_to_rad(5.0);
  model.effects.of(Axis::slew).lag_s = tau_s;
  // Command jumps to cmd at t = 0 and stays.
  JointCommands c;
  c.of(Axis::slew) = RateProfile({0.0, 0.0, 5.0}, {0.0, cmd, cmd});
  const RunLog log = run(model, c, 2.0);
  for (std::size_t k : {10u, 30u, 100u, 200u}) {
    const double t = log.samples[k].t_s;
    EXPECT_NEAR(log.samples[k].joint_rate[kSlew], cmd * (1.0 - std::exp(-t / tau_s)), 1e-7) << t;
    const double travel = cmd * (t - tau_s * (1.0 - std::exp(-t / tau_s)));
    EXPECT_NEAR(log.samples[k].joint[kSlew], travel, 1e-7) << t;
  }
}

TEST(ActuatorEffects, ScaleMultipliesTheJointTravel) {
  CraneModel model = paper_ideal_model();
  model.effects.of(Axis::slew).scale = 0.97;
  const RunLog log = run(model, test::paper_table6_servo_commands(), 6.0);
  EXPECT_NEAR(log.samples.back().joint[kSlew], 0.97 * deg_to_rad(40.0), 1e-9);
}

TEST(ActuatorEffects, BacklashLosesHalfTheGapOnStartAndTheWholeGapOnReversal) {
  CraneModel model = paper_ideal_model();
  const double gap = deg_to_rad(1.0), v = deg_to_rad(4.0);
  model.effects.of(Axis::slew).backlash = gap;
  // +v for 2 s, then -v for 1 s: the drive travels 8 deg out and 4 deg back.
  JointCommands c;
  c.of(Axis::slew) = RateProfile({0.0, 2.0, 2.0, 3.0}, {v, v, -v, -v});
  const RunLog log = run(model, c, 3.5);
  // Out: the joint starts centred, so it lags the drive by half the gap.
  EXPECT_NEAR(log.samples[200].joint[kSlew], 2.0 * v - 0.5 * gap, 1e-6);
  // Reversal: the joint stays put until the drive has crossed the gap (0.25 s at 4 deg/s).
  EXPECT_NEAR(log.samples[220].joint[kSlew], 2.0 * v - 0.5 * gap, 1e-6);
  EXPECT_DOUBLE_EQ(log.samples[220].joint_rate[kSlew], 0.0);
  // Back: now it leads the drive by half the gap.
  EXPECT_NEAR(log.samples[300].joint[kSlew], v + 0.5 * gap, 1e-6);
}

TEST(ActuatorEffects, CoulombFrictionLowersTheSaturatedServoSpeed) {
  CraneModel model = paper_servo_model();
  const double friction_V = 0.8;
  model.effects.of(Axis::slew).coulomb_friction_V = friction_V;
  const RunLog log = run(model, constant_slew_rate(deg_to_rad(30.0), 10.0), 4.0);
  const ServoParams& p = model.actuators.of(Axis::slew);
  // At the saturated speed the friction term is F * tanh(w / band), w ~ 23 rad/s: fully on.
  const double expected =
      p.km_rad_per_V_s * (p.v_max_V + p.v_bias_V - p.v_deadzone_V - friction_V) / p.gear_ratio;
  EXPECT_NEAR(log.samples[300].joint_rate[kSlew], expected, 1e-6 * expected);
  EXPECT_LT(log.samples[300].joint_rate[kSlew], servo_saturated_joint_speed(p, true));
}

TEST(ActuatorEffects, CoulombFrictionRoundsOverItsWidth) {
  // A transition as wide as the saturated motor speed: there the friction costs F tanh(w / width),
  // so the saturated motor speed w solves w = Km (Vmax + Vb - Vdz - F tanh(w / width)).
  CraneModel model = paper_servo_model();
  const double friction_V = 0.8, width_rad_s = 20.0;
  model.effects.of(Axis::slew).coulomb_friction_V = friction_V;
  model.effects.of(Axis::slew).coulomb_friction_width_rad_s = width_rad_s;
  const RunLog log = run(model, constant_slew_rate(deg_to_rad(30.0), 10.0), 4.0);
  const ServoParams& p = model.actuators.of(Axis::slew);
  const double drive_V = p.v_max_V + p.v_bias_V - p.v_deadzone_V;
  double lo = 0.0, hi = p.km_rad_per_V_s * drive_V;  // bisection on the motor speed
  for (int i = 0; i < 100; ++i) {
    const double w = 0.5 * (lo + hi);
    (w < p.km_rad_per_V_s * (drive_V - friction_V * std::tanh(w / width_rad_s)) ? lo : hi) = w;
  }
  const double expected = lo / p.gear_ratio;
  EXPECT_NEAR(log.samples[300].joint_rate[kSlew], expected, 1e-6 * expected);
  // Between the frictionless speed and the speed with the full friction.
  EXPECT_GT(expected, p.km_rad_per_V_s * (drive_V - friction_V) / p.gear_ratio * 1.01);
}

TEST(ActuatorEffects, SharpCoulombFrictionStaysStableAtTheDefaultStep) {
  // A sign this sharp makes the motor's rest pole Km F / (tau width) = 1,900 1/s: RK4 at 2.5 ms
  // would blow up there. The simulator steps within servo_stable_step_s, and the run agrees with
  // one at a tenth of that step.
  CraneModel model = paper_servo_model();
  model.effects.of(Axis::slew).coulomb_friction_V = 1.5;
  model.effects.of(Axis::slew).coulomb_friction_width_rad_s = 0.2;
  EXPECT_LT(servo_stable_step_s(model), 0.0025);
  const JointCommands commands = test::paper_table6_servo_commands();
  const RunLog coarse = run(model, commands, 8.0);
  SimulationOptions fine;
  fine.duration_s = 8.0;
  fine.max_step_s = 0.1 * servo_stable_step_s(model);
  const RunLog reference = simulate_run(model, commands, test::paper_start(), fine);
  ASSERT_EQ(coarse.status, SimulationStatus::completed);
  ASSERT_EQ(coarse.samples.size(), reference.samples.size());
  for (std::size_t k = 0; k < coarse.samples.size(); ++k) {
    ASSERT_NEAR(coarse.samples[k].joint[kSlew], reference.samples[k].joint[kSlew], 1e-6) << k;
    ASSERT_NEAR(coarse.samples[k].swing_tangential_rad, reference.samples[k].swing_tangential_rad,
                1e-6)
        << k;
  }
}

TEST(ActuatorEffects, AMotorTooFastForASixteenthOfTheStepDiverges) {
  // A 1 us motor needs a step of 0.3 us; the run takes no less than a sixteenth of its bound, so
  // it blows up there and says so instead of taking 8,000 times as long.
  CraneModel model = paper_servo_model();
  model.actuators.of(Axis::slew).tau_s = 1e-6;
  EXPECT_EQ(run(model, test::paper_table6_servo_commands(), 8.0).status,
            SimulationStatus::diverged);
}

TEST(ActuatorEffects, StableStepFollowsTheServoPoleAndTheFrictionSlope) {
  CraneModel model = paper_servo_model();
  const ServoParams& p = model.actuators.of(Axis::slew);
  const double pole = (1.0 + p.km_rad_per_V_s * p.kp_V_s_per_rad) / p.tau_s;  // the fastest axis
  EXPECT_DOUBLE_EQ(servo_stable_step_s(model), 2.5 / pole);
  model.effects.of(Axis::slew).coulomb_friction_V = 1.0;
  model.effects.of(Axis::slew).coulomb_friction_width_rad_s = 0.5;
  EXPECT_DOUBLE_EQ(servo_stable_step_s(model),
                   2.5 / (pole + p.km_rad_per_V_s * 1.0 / 0.5 / p.tau_s));
  EXPECT_EQ(servo_stable_step_s(paper_ideal_model()), HUGE_VAL);
}

}  // namespace
}  // namespace swingfree
