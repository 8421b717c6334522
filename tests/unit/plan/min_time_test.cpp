// min_time on the paper case: faster than the paper's 4.66 s and than the duration yardstick,
// swing-free and where it was asked, with default options; hoisting both ways; and the
// bang-coast-bang continuation that the basis option still offers.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

ManeuverRequest paper_min_time() {
  ManeuverRequest r;  // default options: min_time, shaped steps, no max_duration
  r.start = {0.0, deg_to_rad(65.0), 1.0};
  r.end = {deg_to_rad(40.0), deg_to_rad(35.0), 1.0};
  return r;
}

TEST(MinTime, PaperCaseWithDefaultOptionsBeatsThePaperAndTheYardstick) {
  const ManeuverRequest r = paper_min_time();
  ASSERT_EQ(r.objective, Objective::min_time);
  const ManeuverResult res = optimize(r);
  ASSERT_TRUE(res.solver.feasible) << res.solver.stop_reason;
  EXPECT_TRUE(res.solver.violations.empty());
  // Yardstick: slew 40 deg at its saturated 13.51 deg/s (2.961 s) + 0.75 of the 2.006 s period.
  EXPECT_NEAR(duration_yardstick_s(r), 2.961 + 0.75 * 2.006, 0.002);
  EXPECT_LE(res.duration_s, duration_yardstick_s(r));
  // Y2: the same travel + 0.4 of the period (D > T, so D + 0.4 T is the larger branch).
  EXPECT_NEAR(second_duration_yardstick_s(r), 2.961 + 0.4 * 2.006, 0.002);
  EXPECT_LE(res.duration_s, second_duration_yardstick_s(r));
  EXPECT_LT(res.duration_s, 4.46);
  EXPECT_GE(res.duration_s, kinematic_lower_bound_s(r));
  const ManeuverMetrics& m = res.metrics_servo;
  EXPECT_LE(m.residual_of_peak_pct, 1.0);
  for (int a = 0; a < 2; ++a) {
    EXPECT_LE(std::abs(rad_to_deg(m.final_joint_error[a])), 0.1);
    // On target from one period after tf on, not just at the window end.
    EXPECT_LE(rad_to_deg(m.held_joint_error[a]), 0.1);
  }
  // The speed-limited optimum (reference_duration_test.cpp) is 3.46 s: the pulses placed as it
  // places them come within 5 % (measured 3.58 s), below the 3.8 s that is 20 % under the paper.
  EXPECT_EQ(res.plan.of(Axis::slew).basis, Basis::piecewise_linear);
  EXPECT_LE(res.duration_s, 3.8);
  EXPECT_LE(res.duration_s, 1.05 * res.reference_duration_s);
  // Landing the slew needs more than the requested 40 deg: the dead-zone stops it short.
  EXPECT_GT(res.plan.of(Axis::slew).commanded_distance(), deg_to_rad(40.0));
  // Done for good within about a period of the command's end (period 2.006 s at 1 m).
  EXPECT_GE(m.settle_time_s, res.duration_s);
  EXPECT_LT(m.settle_time_s, res.duration_s + 2.01);
}

// A swing sensor's offset and delay change what the crane reports, not how the load swings: the
// plan is the one without them, and it meets its tolerances (a constant offset would otherwise
// read as a swing that never ends).
TEST(MinTime, SwingSensorEffectsDoNotChangeThePlan) {
  const ManeuverRequest plain = paper_min_time();
  ManeuverRequest sensed = plain;
  sensed.model.effects.sensor_offset_tangential_rad = deg_to_rad(1.0);
  sensed.model.effects.sensor_offset_radial_rad = deg_to_rad(-1.5);
  sensed.model.effects.sensor_delay_s = 0.05;
  const ManeuverResult a = optimize(plain), b = optimize(sensed);
  EXPECT_TRUE(b.solver.feasible) << b.solver.stop_reason;
  EXPECT_EQ(a.duration_s, b.duration_s);
  for (Axis axis : {Axis::slew, Axis::luff}) {
    EXPECT_EQ(a.plan.of(axis).knots.knot_times_s(), b.plan.of(axis).knots.knot_times_s());
    EXPECT_EQ(a.plan.of(axis).knots.knot_rates(), b.plan.of(axis).knots.knot_rates());
  }
  EXPECT_EQ(a.metrics_model.residual_of_peak_pct, b.metrics_model.residual_of_peak_pct);
}

TEST(MinTime, BangCoastBangMoreChainsNeverLengthenTheManeuver) {
  // The first chain runs the same with or without a second; from 5.1 s the second start's chain
  // ends in a shorter basin (docs/optimizer.md).
  ManeuverRequest r = test::paper_case(paper_servo_model(), Saturation::allowed, 5.1);
  r.objective = Objective::min_time;
  r.basis = Basis::bang_coast_bang;
  OptimizerSettings two;
  two.min_time_chains = 2;
  const ManeuverResult one_chain = optimize(r);
  const ManeuverResult two_chains = optimize(r, {}, two);
  ASSERT_TRUE(one_chain.solver.feasible && two_chains.solver.feasible);
  EXPECT_LE(two_chains.duration_s, one_chain.duration_s);
  EXPECT_GT(two_chains.solver.evaluations, one_chain.solver.evaluations);
  EXPECT_LE(two_chains.metrics_servo.residual_of_peak_pct, r.residual_tolerance_pct);
  EXPECT_LE(rad_to_deg(two_chains.metrics_servo.held_joint_error[0]), 0.1);
}

// Hoisting changes the period while the axes move: the families time their pulses and steps with
// the period the swing has at that moment (the reference's time-varying pendulum), lengthening
// and shortening alike. Measured: 1.03-1.04 of the reference.
TEST(MinTime, HoistingEitherWayEndsSwingFreeNearTheReference) {
  const std::array<std::array<StartConfiguration, 2>, 4> moves{{
      {{{0.0, deg_to_rad(45.0), 0.8}, {deg_to_rad(30.0), deg_to_rad(45.0), 1.2}}},
      {{{0.0, deg_to_rad(45.0), 1.2}, {deg_to_rad(30.0), deg_to_rad(45.0), 0.8}}},
      {{{0.0, deg_to_rad(45.0), 0.8}, {0.0, deg_to_rad(65.0), 1.1}}},
      {{{0.0, deg_to_rad(45.0), 1.1}, {0.0, deg_to_rad(65.0), 0.8}}},
  }};
  for (const auto& [start, end] : moves) {
    ManeuverRequest r;
    r.start = start;
    r.end = end;
    const ManeuverResult res = optimize(r);
    SCOPED_TRACE(::testing::Message() << "cable " << start.cable_m << " -> " << end.cable_m);
    ASSERT_TRUE(res.solver.feasible) << res.solver.stop_reason;
    EXPECT_LE(res.metrics_servo.residual_of_peak_pct, 1.0);
    EXPECT_LE(std::abs(res.metrics_servo.final_joint_error[2]), r.cable_tolerance_m);
    for (int a = 0; a < 2; ++a) EXPECT_LE(rad_to_deg(res.metrics_servo.held_joint_error[a]), 0.1);
    EXPECT_LE(res.duration_s, 1.06 * res.reference_duration_s);
  }
}

}  // namespace
}  // namespace swingfree
