// The joint servos of the seed paper (eqs 4-10, Table 2, motor side with gear ratio N): saturated
// speeds, the slew dead-zone's positioning error and rest band, the linear-range response
// against the closed-loop solution, the quasi-static end error against the full servo, the slow
// position mode's lag and decay, a drain spike's cost in a coast and at rest, and an equilibrium
// start that does not move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_test_support.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree {
namespace {

constexpr int kSlew = static_cast<int>(Axis::slew);
constexpr int kLuff = static_cast<int>(Axis::luff);
constexpr int kHoist = static_cast<int>(Axis::hoist);
constexpr double kDrumRadius_m = 0.017;

// A constant joint-rate command on one axis from t = 0 to t_end, zero afterwards.
JointCommands constant_command(int axis, double rate, double t_end_s) {
  JointCommands c;
  c.axis[axis] = RateProfile({0.0, t_end_s, t_end_s}, {rate, rate, 0.0});
  return c;
}

RunLog run(const CraneModel& model, const JointCommands& c, const StartConfiguration& start,
           double duration_s, double sample_hz = SimulationOptions{}.sample_hz,
           double max_step_s = SimulationOptions{}.max_step_s) {
  SimulationOptions options;
  options.duration_s = duration_s;
  options.sample_hz = sample_hz;
  options.max_step_s = max_step_s;
  RunLog log = simulate_run(model, c, start, options);
  EXPECT_EQ(log.status, SimulationStatus::completed);
  return log;
}

const StartConfiguration kStart{deg_to_rad(10.0), deg_to_rad(45.0), 1.0};

// Saturated joint speed Km (Vmax + Vb - Vdz) / N, from Table 2's numbers as printed (deg/s per V
// for Km): slew and luff in deg/s, the hoist in m/s of cable (drum radius times drum rate).
TEST(Servo, SaturatedJointSpeedPerAxisAndDirection) {
  struct Case {
    int axis;
    double command;   // far beyond the saturation speed (rad/s or m/s)
    double expected;  // rad/s or m/s
  };
  const Case cases[] = {
      {kSlew, +2.0, deg_to_rad(145.0 * (10.0 - 0.33 - 0.35) / 100.0)},
      {kSlew, -2.0, deg_to_rad(145.0 * (-10.0 - 0.33 + 0.35) / 100.0)},
      {kLuff, +2.0, deg_to_rad(143.0 * (11.3 - 1.85) / 100.0)},
      {kLuff, -2.0, deg_to_rad(143.0 * (-11.3 - 1.85) / 100.0)},
      {kHoist, +1.0, kDrumRadius_m * deg_to_rad(177.0 * (11.0 + 0.50) / 10.0)},
      {kHoist, -1.0, kDrumRadius_m * deg_to_rad(177.0 * (-10.0 + 0.50) / 10.0)},
  };
  const CraneModel model = paper_servo_model();
  for (const Case& c : cases) {
    const RunLog log = run(model, constant_command(c.axis, c.command, 2.0), kStart, 1.0);
    // One second is 100 motor time constants: the transient has decayed to e^-100.
    const double steady = log.samples.back().joint_rate[c.axis];
    std::printf("%s %+.0f: saturated joint speed %.9g (expected %.9g)\n",
                axis_name(static_cast<Axis>(c.axis)), c.command, steady, c.expected);
    EXPECT_NEAR(steady, c.expected, 1e-9 * std::abs(c.expected));
    const ServoParams& p = model.actuators.servo[c.axis];
    const double per_joint = c.axis == kHoist ? kDrumRadius_m : 1.0;
    EXPECT_NEAR(per_joint * servo_saturated_joint_speed(p, c.command > 0.0), c.expected,
                1e-12 * std::abs(c.expected));
  }
}

// The dead band holds the slew wherever its motor stops with |KI e + Vb| <= Vdz: the joint ends
// between (Vdz + Vb)/(KI N) beyond and (Vdz - Vb)/(KI N) short of its target (Table 2: -0.04 deg
// and 1.36 deg short). A move that winds the loop up (here the paper's saturating slew, 40 deg in
// 4.66 s) ends outside the band and creeps on the slow pole (~0.088 1/s) onto its edge: exactly
// (Vdz - Vb)/(KI N) short moving positively, (Vdz + Vb)/(KI N) moving negatively. A gently
// decelerated move can stop anywhere inside the band.
TEST(Servo, SlewDeadZoneLeavesItsSteadyStateError) {
  const CraneModel model = paper_servo_model();
  const double ki_V_per_deg = 0.005, n = 100.0, vdz = 0.35, vb = -0.33;
  const double upper_short_deg = (vdz - vb) / (ki_V_per_deg * n);
  const double lower_short_deg = -(vdz + vb) / (ki_V_per_deg * n);
  struct Case {
    BangCoastBang move;
    bool creeps_onto_edge;
  };
  const Case cases[] = {{{1.73, 2.58, 4.66, deg_to_rad(40.0)}, true},
                        {{1.73, 2.58, 4.66, deg_to_rad(-40.0)}, true},
                        {{2.0, 2.0, 5.0, deg_to_rad(10.0)}, false}};
  for (const Case& c : cases) {
    const JointCommands cmd = test::bcb_commands(c.move, BangCoastBang{}, BangCoastBang{});
    // 250 s: after the move the creep has decayed by exp(-0.088 * 245) ~ 4e-10.
    const RunLog log = run(model, cmd, kStart, 250.0, 10.0);
    const double move_deg = rad_to_deg(c.move.distance);
    const double target_deg = rad_to_deg(kStart.slew_rad) + move_deg;
    const double final_deg = rad_to_deg(log.samples.back().joint[kSlew]);
    const double shortfall_deg = move_deg > 0.0 ? target_deg - final_deg : final_deg - target_deg;
    std::printf("slew move %+.0f deg in %.2f s: ends %.9f deg short\n", move_deg, c.move.tf_s,
                shortfall_deg);
    EXPECT_NEAR(rad_to_deg(log.samples.back().joint_rate[kSlew]), 0.0, 1e-9);
    // The band, seen from the direction of the move.
    const double near_edge = move_deg > 0.0 ? lower_short_deg : -upper_short_deg;
    const double far_edge = move_deg > 0.0 ? upper_short_deg : -lower_short_deg;
    if (c.creeps_onto_edge) {
      EXPECT_NEAR(shortfall_deg, far_edge, 1e-6);
    } else {
      EXPECT_GT(shortfall_deg, near_edge);
      EXPECT_LT(shortfall_deg, far_edge);
    }
  }
}

// Linear range of eqs 4-8 (no saturation, no dead-zone): on the motor side
//   tau x'' + (1 + Km Kp) x' + Km KI x = Km (Kp + Kf) c' + Km KI c,
// with c the commanded motor angle; the bias is held by the rest error. For c = r t the response
// from rest is r t + A + c1 e^{s1 t} + c2 e^{s2 t}, A = r (Km Kf - 1) / (Km KI), s1,2 the roots
// of tau s^2 + (1 + Km Kp) s + Km KI = 0. A rate held for T and then dropped to zero is, by
// linearity, y(t) - y(t - T).
struct ClosedLoop {
  double tau, a1, a0, b1;  // tau s^2 + a1 s + a0, feed-forward b1 = Km (Kp + Kf)
  // Motor-angle response to a unit commanded motor rate from t = 0 (zero before).
  double ramp_response(double t) const {
    if (t <= 0.0) return 0.0;
    const double disc = std::sqrt(a1 * a1 - 4.0 * tau * a0);
    const double s1 = (-a1 + disc) / (2.0 * tau), s2 = (-a1 - disc) / (2.0 * tau);
    const double a = (b1 - a1) / a0;  // = (Km Kf - 1) / (Km KI)
    const double c1 = (s2 * a - 1.0) / (s1 - s2), c2 = -a - c1;
    return t + a + c1 * std::exp(s1 * t) + c2 * std::exp(s2 * t);
  }
};

TEST(Servo, LinearRangeResponseMatchesClosedLoopPoles) {
  struct Case {
    int axis;
    double km_deg_per_V_s, kp_V_s_per_deg, ki_V_per_deg, kf_V_s_per_deg, n;
    double joint_per_motor_rad;  // 1/N (luff) or r/N (hoist)
    double rate;                 // joint rate command, rad/s or m/s
  };
  const Case cases[] = {
      {kLuff, 143.0, 0.02, 0.025, 0.0056, 100.0, 1.0 / 100.0, deg_to_rad(1.0)},
      {kHoist, 177.0, 0.02, 0.025, 0.0050, 10.0, kDrumRadius_m / 10.0, 0.005},
  };
  const CraneModel model = paper_servo_model();
  const double hold_s = 2.0, duration_s = 8.0;
  for (const Case& c : cases) {
    // Km*Kp, Km*KI, Km*Kf are unit-free or 1/s in degrees as in radians.
    const ClosedLoop loop{0.01, 1.0 + c.km_deg_per_V_s * c.kp_V_s_per_deg,
                          c.km_deg_per_V_s * c.ki_V_per_deg,
                          c.km_deg_per_V_s * (c.kp_V_s_per_deg + c.kf_V_s_per_deg)};
    const double start = c.axis == kLuff ? kStart.luff_rad : kStart.cable_m;
    const double motor_rate = c.rate / c.joint_per_motor_rad;
    const double moved = c.rate * hold_s;
    // The difference is the integrator's, on the fast motor pole (h s2 ~ -1 at the default step);
    // at 1e-4 s it is down to round-off.
    struct Step {
      double max_step_s, tolerance;
    };
    for (const Step step : {Step{SimulationOptions{}.max_step_s, 1e-5}, Step{1e-4, 1e-10}}) {
      const RunLog log = run(model, constant_command(c.axis, c.rate, hold_s), kStart, duration_s,
                             SimulationOptions{}.sample_hz, step.max_step_s);
      double worst = 0.0;
      for (const Sample& s : log.samples) {
        const double motor = motor_rate * (loop.ramp_response(s.t_s) -
                                           loop.ramp_response(s.t_s - hold_s));
        worst =
            std::max(worst, std::abs(s.joint[c.axis] - (start + c.joint_per_motor_rad * motor)));
      }
      std::printf("%s linear response, step %.4g s: max error %.3e of a %.3g move\n",
                  axis_name(static_cast<Axis>(c.axis)), step.max_step_s, worst, moved);
      EXPECT_LT(worst, step.tolerance * moved);
    }
  }
}

// The band the servo rests in is the dead band of the test above, from the servo's parameters.
TEST(Servo, RestBandIsTheDeadBandOfThePositionError) {
  const CraneModel model = paper_servo_model();
  ServoRestBand band;
  ASSERT_TRUE(servo_rest_band(model.actuators.of(Axis::slew), &band));
  // Table 2 slew: (-Vdz - Vb)/KI and (Vdz - Vb)/KI, KI = 0.005 V per motor degree.
  EXPECT_NEAR(rad_to_deg(band.lo_rad), -0.02 / 0.005, 1e-9);
  EXPECT_NEAR(rad_to_deg(band.hi_rad), 0.68 / 0.005, 1e-9);
  // The luff has no dead-zone: its band is the one rest error that holds its bias.
  ASSERT_TRUE(servo_rest_band(model.actuators.of(Axis::luff), &band));
  double rest = 0.0;
  ASSERT_TRUE(servo_rest_position_error(model.actuators.of(Axis::luff), &rest));
  EXPECT_DOUBLE_EQ(band.lo_rad, rest);
  EXPECT_DOUBLE_EQ(band.hi_rad, rest);
  ServoParams no_integral = model.actuators.of(Axis::slew);
  no_integral.ki_V_per_rad = 0.0;
  EXPECT_FALSE(servo_rest_band(no_integral, &band));
}

// The servo integrated alone against the full simulation: the error the simulated joint leaves
// behind its command, e0 + N (commanded travel - joint travel), for moves of either sign on the
// slew (dead-zone, slow integral path) and the luff (bias, faster path), at speeds up to 97 % of
// the saturated one and with a command far beyond it. The two integrate the same equations with
// different steps (0.5 ms against 2.5 ms with knots on step boundaries): they agree to 1e-4 of
// the error.
TEST(Servo, EndErrorOfTheServoAloneMatchesTheFullSimulation) {
  const CraneModel model = paper_servo_model();
  struct Case {
    int axis;
    double distance_deg;
    double speed_fraction;
  };
  const Case cases[] = {{kSlew, 120.0, 0.97}, {kSlew, -150.0, 0.8}, {kSlew, 40.0, 0.5},
                        {kSlew, 40.0, 3.0},   {kLuff, 50.0, 0.97},  {kLuff, -60.0, 0.9}};
  for (const Case& c : cases) {
    const ServoParams& p = model.actuators.servo[c.axis];
    const double speed =
        c.speed_fraction * std::abs(servo_saturated_joint_speed(p, c.distance_deg > 0.0));
    const double ramp_s = 0.05;
    // On the sample grid, so that the last sample is the command's end.
    const double coast_end_s =
        std::round(100.0 * std::abs(deg_to_rad(c.distance_deg)) / speed) / 100.0;
    const double rate = std::copysign(speed, c.distance_deg);
    JointCommands cmd;
    cmd.axis[c.axis] = RateProfile({0.0, ramp_s, coast_end_s, coast_end_s + ramp_s},
                                   {0.0, rate, rate, 0.0});
    const double tf_s = coast_end_s + ramp_s;
    const RunLog log = run(model, cmd, kStart, tf_s);
    double start_error = 0.0;
    ASSERT_TRUE(servo_rest_position_error(p, &start_error));
    const double start_joint = c.axis == kSlew ? kStart.slew_rad : kStart.luff_rad;
    const double simulated =
        start_error + p.gear_ratio * (cmd.axis[c.axis].integral_to(tf_s) -
                                      (log.samples.back().joint[c.axis] - start_joint));
    const double estimated = servo_end_position_error_rad(p, cmd.axis[c.axis], start_error);
    std::printf("%s %+.0f deg at %.0f %%: end error %.6f deg (servo alone %.6f), joint units\n",
                axis_name(static_cast<Axis>(c.axis)), c.distance_deg, 100 * c.speed_fraction,
                rad_to_deg(simulated) / p.gear_ratio, rad_to_deg(estimated) / p.gear_ratio);
    EXPECT_NEAR(estimated, simulated, 1e-4 * std::abs(simulated - start_error));
  }
}

// After the command's end the joint moves by what the servo's error loses: the servo alone's
// errors at two later times against the full simulation's joint travel between them, on a long
// slew whose error ends beyond the dead-zone band and creeps out on the slow integral path.
TEST(Servo, CreepAfterTheCommandIsWhatTheServoAlonesErrorLoses) {
  const CraneModel model = paper_servo_model();
  const ServoParams& p = model.actuators.servo[kSlew];
  const double speed = 0.97 * servo_saturated_joint_speed(p, true);
  const double coast_end_s = std::round(100.0 * deg_to_rad(120.0) / speed) / 100.0;
  const double tf_s = coast_end_s + 0.05;
  JointCommands cmd;
  cmd.axis[kSlew] = RateProfile({0.0, 0.05, coast_end_s, tf_s}, {0.0, speed, speed, 0.0});
  const double t1_s = tf_s + 2.0, t2_s = tf_s + 8.0;
  const RunLog log = run(model, cmd, kStart, t2_s);
  const auto joint_at = [&](double t_s) {
    return log.samples[static_cast<std::size_t>(std::lround(100.0 * t_s))].joint[kSlew];
  };
  double start_error = 0.0;
  ASSERT_TRUE(servo_rest_position_error(p, &start_error));
  const std::vector<double> e =
      servo_position_errors_rad(p, cmd.axis[kSlew], start_error, {tf_s, t1_s, t2_s});
  // The first time is the command's end: the same integration as servo_end_position_error_rad.
  EXPECT_EQ(e[0], servo_end_position_error_rad(p, cmd.axis[kSlew], start_error));
  const double simulated_creep = joint_at(t2_s) - joint_at(t1_s);
  const double estimated_creep = (e[1] - e[2]) / p.gear_ratio;
  std::printf("slew +120 deg: creep from tf + 2 s to tf + 8 s %.6f deg (servo alone %.6f)\n",
              rad_to_deg(simulated_creep), rad_to_deg(estimated_creep));
  EXPECT_GT(rad_to_deg(simulated_creep), 0.1);  // a creep that the hold would see
  EXPECT_NEAR(estimated_creep, simulated_creep, 1e-3 * simulated_creep);
}

// The linear range's slow mode (servo_slow_mode) against the servo integrated alone: a steady
// command at half the saturated speed, long against the mode's time constant, leaves the error
// at the band's edge plus lag times rate; after the command the error decays onto that edge at
// the mode's rate. Slew (dead-zone band, 0.088 1/s) and luff (bias point, 0.93 1/s).
TEST(Servo, SlowModeSetsTheLagOfASteadyCommandAndItsDecay) {
  const CraneModel model = paper_servo_model();
  for (int axis : {kSlew, kLuff}) {
    const ServoParams& p = model.actuators.servo[axis];
    const ServoSlowMode mode = servo_slow_mode(p);
    ServoRestBand band;
    double start_error = 0.0;
    ASSERT_TRUE(servo_rest_band(p, &band));
    ASSERT_TRUE(servo_rest_position_error(p, &start_error));
    const double rate = 0.5 * servo_saturated_joint_speed(p, true);
    const double tf_s = 20.0 / mode.rate_per_s;  // e^-20 of the start transient left
    const RateProfile cmd({0.0, tf_s, tf_s}, {rate, rate, 0.0});
    const double t1_s = tf_s + 0.5 / mode.rate_per_s, t2_s = tf_s + 1.5 / mode.rate_per_s;
    const std::vector<double> e =
        servo_position_errors_rad(p, cmd, start_error, {tf_s - 1.0, t1_s, t2_s});
    const double lag = e[0] - band.hi_rad;  // motor rad
    std::printf("%s: slow mode %.4f 1/s, lag %.4f s; steady error beyond the band %.4f deg "
                "(lag * rate %.4f deg), joint units\n",
                axis_name(static_cast<Axis>(axis)), mode.rate_per_s, mode.lag_s,
                rad_to_deg(lag) / p.gear_ratio, rad_to_deg(mode.lag_s * rate));
    EXPECT_NEAR(lag, mode.lag_s * rate * p.gear_ratio, 1e-6 * lag);
    const double decay_per_s =
        std::log((e[1] - band.hi_rad) / (e[2] - band.hi_rad)) / (t2_s - t1_s);
    EXPECT_NEAR(decay_per_s, mode.rate_per_s, 1e-3 * mode.rate_per_s);
  }
  ServoParams no_integral = model.actuators.servo[kSlew];
  no_integral.ki_V_per_rad = 0.0;
  EXPECT_EQ(servo_slow_mode(no_integral).rate_per_s, 0.0);
}

// A drain spike (docs/optimizer.md, "What the servo model allows"): two command samples far beyond
// the saturated speed, against the motion. During a coast beyond the saturated speed the slew's
// amplifier swings from one limit to the other, at rest only from zero to one: the same spike
// costs the coasting joint over twice the travel it costs the resting one (2.8 times here; the
// motor's drive changes twice as much), and that travel is the kick the payload gets (the spike
// is far shorter than the period). So halves of a drain, one in the coast and one after the
// stop, do not kick alike, as they would on the linear pendulum.
TEST(Servo, ADrainSpikeDuringACoastKicksHarderThanOneAtRest) {
  const CraneModel model = paper_servo_model();
  const ServoParams& p = model.actuators.servo[kSlew];
  const double speed = 1.03 * servo_saturated_joint_speed(p, true);
  const double stop_s = 4.0;
  const RateProfile coast({0.0, 0.02, stop_s, stop_s + 0.02}, {0.0, speed, speed, 0.0});
  // The coast, with a spike of area 2 deg from at_s (none where at_s < 0): 15 saturated speeds.
  const auto with_spike_at = [&](double at_s) {
    const double peak = at_s < 0.0 ? 0.0 : -deg_to_rad(200.0);
    const RateProfile spike({at_s, at_s + 0.01, at_s + 0.02}, {0.0, peak, 0.0});
    std::vector<double> t = coast.knot_times_s();
    if (at_s >= 0.0) t.insert(t.end(), spike.knot_times_s().begin(), spike.knot_times_s().end());
    std::sort(t.begin(), t.end());
    std::vector<double> v;
    for (double tk : t) v.push_back(coast.rate_at(tk) + (at_s >= 0.0 ? spike.rate_at(tk) : 0.0));
    JointCommands c;
    c.axis[kSlew] = RateProfile(t, v);
    return run(model, c, kStart, 12.0);
  };
  const RunLog plain = with_spike_at(-1.0);
  const RunLog in_coast = with_spike_at(2.0);
  const RunLog at_rest = with_spike_at(8.0);
  const auto joint_at = [](const RunLog& log, double t_s) {
    return log.samples[static_cast<std::size_t>(std::lround(100.0 * t_s))].joint[kSlew];
  };
  const double coast_cost = joint_at(plain, 3.5) - joint_at(in_coast, 3.5);
  const double rest_cost = joint_at(plain, 9.5) - joint_at(at_rest, 9.5);
  std::printf("a 2 deg drain spike costs the joint %.4f deg in a coast at 1.03 saturated speeds, "
              "%.4f deg at rest\n", rad_to_deg(coast_cost), rad_to_deg(rest_cost));
  EXPECT_GT(rest_cost, 0.0);
  EXPECT_GT(coast_cost, 2.0 * rest_cost);
}

// Zero commands from a rest start: the servos hold their bias and the payload hangs still (with
// wind, at its tilted rest direction), to round-off.
TEST(Servo, EquilibriumStartDoesNotMove) {
  for (const double wind_mps2 : {0.0, 0.5}) {
    CraneModel model = paper_servo_model();
    model.effects.wind_x_mps2 = wind_mps2;
    model.effects.wind_y_mps2 = -0.5 * wind_mps2;
    const StartConfiguration start{deg_to_rad(-15.0), deg_to_rad(48.0), 1.15};
    const RunLog log = run(model, JointCommands{}, start, 20.0);
    const SwingState rest = rest_swing(model.geometry, model.effects, start.slew_rad);
    const double start_joint[kAxisCount] = {start.slew_rad, start.luff_rad, start.cable_m};
    for (const Sample& s : log.samples) {
      for (int a = 0; a < kAxisCount; ++a) {
        ASSERT_NEAR(s.joint[a], start_joint[a], 1e-12) << axis_name(static_cast<Axis>(a))
                                                       << " at t = " << s.t_s;
      }
      ASSERT_NEAR(s.swing_tangential_rad, rest.tangential_rad, 1e-12) << "t = " << s.t_s;
      ASSERT_NEAR(s.swing_radial_rad, rest.radial_rad, 1e-12) << "t = " << s.t_s;
    }
  }
}

}  // namespace
}  // namespace swingfree
