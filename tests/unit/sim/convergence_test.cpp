// The integrator: its observed order on a smooth case, and the default step's error on the seed
// paper's test maneuver against a 10x finer reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_test_support.hpp"

namespace swingfree {
namespace {

using test::max_abs_difference;

RunLog run_with_step(const CraneModel& model, const JointCommands& c,
                     const StartConfiguration& start, double duration_s, double max_step_s) {
  SimulationOptions options;
  options.duration_s = duration_s;
  options.max_step_s = max_step_s;
  RunLog log = simulate_run(model, c, start, options);
  EXPECT_EQ(log.status, SimulationStatus::completed);
  return log;
}

// Largest swing-angle difference between two runs on the same sample grid, rad.
double max_swing_difference_rad(const RunLog& a, const RunLog& b) {
  return std::max(
      max_abs_difference(a.samples, b.samples, [](const Sample& s) { return s.swing_tangential_rad; }),
      max_abs_difference(a.samples, b.samples, [](const Sample& s) { return s.swing_radial_rad; }));
}

// A smooth bump of joint rate, peak * sin^2(pi t / T), as knots every 0.05 s: on the 100 Hz sample
// grid, so that every step size below divides every piece and each piece is integrated with
// exactly that step.
RateProfile smooth_bump(double peak, double duration_s) {
  std::vector<double> t, rate;
  const int pieces = static_cast<int>(std::lround(duration_s / 0.05));
  for (int k = 0; k <= pieces; ++k) {
    const double tk = 0.05 * k;
    t.push_back(tk);
    rate.push_back(peak * std::pow(std::sin(kPi * tk / duration_s), 2));
  }
  return RateProfile(std::move(t), std::move(rate));
}

// Luff and hoist servos in their linear range (no saturation, no dead-zone: the slew, whose
// dead-zone is a kink, is left at rest inside its dead band) carrying the payload. On such a
// smooth problem RK4's global error falls 16-fold per halving of the step. The smallest error
// (5e-15 rad on a 0.03 rad swing) is still fifty times the round-off of the reference.
TEST(Integrator, ObservedOrderIsFourOnASmoothCase) {
  JointCommands c;
  c.of(Axis::luff) = smooth_bump(deg_to_rad(3.0), 3.0);
  c.of(Axis::hoist) = smooth_bump(0.006, 2.5);
  const CraneModel model = paper_servo_model();
  const StartConfiguration start{0.0, deg_to_rad(50.0), 1.0};
  const double duration_s = 5.0, h = 0.001;
  const RunLog reference = run_with_step(model, c, start, duration_s, h / 64.0);
  double error[3];
  for (int i = 0; i < 3; ++i) {
    error[i] = max_swing_difference_rad(
        run_with_step(model, c, start, duration_s, h / (1 << i)), reference);
  }
  const double order1 = std::log2(error[0] / error[1]), order2 = std::log2(error[1] / error[2]);
  std::printf("errors at h = %g, h/2, h/4: %.3e %.3e %.3e; observed orders %.3f %.3f\n", h,
              error[0], error[1], error[2], order1, order2);
  EXPECT_GT(order1, 3.5);
  EXPECT_LT(order1, 4.5);
  EXPECT_GT(order2, 3.5);
  EXPECT_LT(order2, 4.5);
}

// The default step on the paper's test maneuver (servo model, Table 6 "with actuator dynamics",
// command end + 4 periods) against a 10x finer step. The servo's saturation and the slew's
// dead-zone are kinks inside steps, where RK4 loses its order: this is the number that counts.
TEST(Integrator, DefaultStepErrorOnPaperManeuverIsBelowFiveMillidegrees) {
  const JointCommands c = test::paper_table6_servo_commands();
  const StartConfiguration start = test::paper_start();
  const double h = SimulationOptions{}.max_step_s;
  for (const CraneModel& model : {paper_servo_model(), paper_ideal_model()}) {
    const double duration_s = default_duration_s(model, c, start);
    const RunLog coarse = run_with_step(model, c, start, duration_s, h);
    const RunLog fine = run_with_step(model, c, start, duration_s, h / 10.0);
    const double error_deg = rad_to_deg(max_swing_difference_rad(coarse, fine));
    std::printf("%s model, step %g s over %.3f s: max swing error %.3e deg\n",
                model.actuators.model == ActuatorModel::servo ? "servo" : "ideal", h, duration_s,
                error_deg);
    EXPECT_LE(error_deg, 0.005);
  }
}

// The payload's step on the servos' motion: at 10 ms and at 5 ms the servos take the same 2.5 ms
// sub-steps, so the two runs differ only by the payload's step. The servo's fast pole shapes the
// joints' acceleration within a step; without the shift that gives the payload step the joints'
// exact rate change and travel (physics.md, "Integration") the two parted by 4.2e-3 deg here;
// with it, 6.0e-6 deg.
TEST(Integrator, ThePayloadStepFeelsTheServosKicksWhereTheyHappen) {
  const JointCommands c = test::paper_table6_servo_commands();
  const StartConfiguration start = test::paper_start();
  const CraneModel model = paper_servo_model();
  ASSERT_GE(servo_stable_step_s(model), 0.0025);
  const double duration_s = default_duration_s(model, c, start);
  const double error_deg = rad_to_deg(max_swing_difference_rad(
      run_with_step(model, c, start, duration_s, 0.01),
      run_with_step(model, c, start, duration_s, 0.005)));
  std::printf("payload step 10 ms against 5 ms, servo sub-steps 2.5 ms: max swing difference "
              "%.3e deg\n", error_deg);
  EXPECT_LE(error_deg, 1e-5);
}

// A drain spike (docs/optimizer.md, "What the servo model allows"): two command samples far
// beyond the saturated speed saturate the slew's amplifier and release it within milliseconds,
// kinks that RK4 at the servo's stable step misplaces; there the servos take finer sub-steps
// (physics.md, "Integration"). Against a 10x finer reference the default step stays within the
// smooth case's error.
TEST(Integrator, ADrainSpikeAtTheDefaultStepIsTheFineStepsRun) {
  JointCommands c = test::paper_table6_servo_commands();
  RateProfile& slew = c.axis[static_cast<int>(Axis::slew)];
  std::vector<double> t = slew.knot_times_s(), rate = slew.knot_rates();
  const double end_s = t.back();
  const double peak = -deg_to_rad(300.0);  // 22 saturated speeds, against the motion
  t.insert(t.end(), {end_s + 0.01, end_s + 0.02});
  rate.insert(rate.end(), {peak, 0.0});
  slew = RateProfile(t, rate);
  const StartConfiguration start = test::paper_start();
  const CraneModel model = paper_servo_model();
  const double duration_s = default_duration_s(model, c, start);
  const double h = SimulationOptions{}.max_step_s;
  const double error_deg = rad_to_deg(max_swing_difference_rad(
      run_with_step(model, c, start, duration_s, h),
      run_with_step(model, c, start, duration_s, h / 10.0)));
  std::printf("with a drain spike, step %g s: max swing error %.3e deg\n", h, error_deg);
  EXPECT_LE(error_deg, 0.005);
}

}  // namespace
}  // namespace swingfree
