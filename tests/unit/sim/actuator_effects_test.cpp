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

}  // namespace
}  // namespace swingfree
