// min_time on the paper case: faster than the paper's 4.66 s, swing-free and where it was asked.
#include <gtest/gtest.h>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

TEST(MinTime, PaperCaseOnTheServoBeatsThePaper) {
  // max_duration 5 s: the continuation starts from a plan feasible there (docs/optimizer.md).
  ManeuverRequest r = test::paper_case(paper_servo_model(), Saturation::allowed, 5.0);
  r.objective = Objective::min_time;
  const ManeuverResult res = optimize(r);
  ASSERT_TRUE(res.solver.feasible) << res.solver.stop_reason;
  EXPECT_LT(res.duration_s, 4.66);
  EXPECT_GE(res.duration_s, kinematic_lower_bound_s(r));
  const ManeuverMetrics& m = res.metrics_servo;
  EXPECT_LE(m.residual_fraction_tangential_pct, 1.0);
  EXPECT_LE(m.residual_fraction_radial_pct, 1.0);
  EXPECT_LE(std::abs(rad_to_deg(m.final_joint_error[0])), 0.1);
  EXPECT_LE(std::abs(rad_to_deg(m.final_joint_error[1])), 0.1);
  // On target from one period after tf on, not just at the window end.
  EXPECT_LE(rad_to_deg(m.held_joint_error[0]), 0.1);
  EXPECT_LE(rad_to_deg(m.held_joint_error[1]), 0.1);
  // Landing the slew needs more than the requested 40 deg: the dead-zone stops it short.
  EXPECT_GT(res.plan.of(Axis::slew).profile.distance, deg_to_rad(40.0));
  // Done for good within about a period of the command's end (period 2.006 s at 1 m).
  EXPECT_GE(m.settle_time_s, res.duration_s);
  EXPECT_LT(m.settle_time_s, res.duration_s + 2.01);
}

TEST(MinTime, MoreChainsNeverLengthenTheManeuver) {
  // The first chain runs the same with or without a second; from 5.1 s the second start's chain
  // ends in a shorter basin (docs/optimizer.md).
  ManeuverRequest r = test::paper_case(paper_servo_model(), Saturation::allowed, 5.1);
  r.objective = Objective::min_time;
  OptimizerSettings two;
  two.min_time_chains = 2;
  const ManeuverResult one_chain = optimize(r);
  const ManeuverResult two_chains = optimize(r, {}, two);
  ASSERT_TRUE(one_chain.solver.feasible && two_chains.solver.feasible);
  EXPECT_LE(two_chains.duration_s, one_chain.duration_s);
  EXPECT_GT(two_chains.solver.evaluations, one_chain.solver.evaluations);
  EXPECT_LE(two_chains.metrics_servo.max_residual_fraction_pct(), r.residual_tolerance_pct);
  EXPECT_LE(rad_to_deg(two_chains.metrics_servo.held_joint_error[0]), 0.1);
}

}  // namespace
}  // namespace swingfree
