// min_time across the workspace with default options: a fixed set of maneuvers of every kind
// (three axes, slew and luff, slew only, luff only, hoist only, 1-3 deg moves; both saturation
// modes), each within the yardstick Y (duration_yardstick_s) and checked by flying its plan
// again rather than by trusting the solver's flag; a larger max_duration never gives a longer
// maneuver; a slew alone raises the luff and lowers it again to end within Y2, a little above the
// straight line's optimum; and a long slew under saturation: avoid, whose servo cannot be drained
// and so cannot hold the joint in time, is reported as infeasible, naming the tolerance it misses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "swingfree/plan/optimizer.hpp"
#include "swingfree/plan/plan_evaluation.hpp"

namespace swingfree {
namespace {

struct Case {
  double start[3];  // slew deg, luff deg, cable m
  double end[3];
  Saturation saturation;
};

ManeuverRequest request(const Case& c) {
  ManeuverRequest r;
  r.saturation = c.saturation;
  r.start = {deg_to_rad(c.start[0]), deg_to_rad(c.start[1]), c.start[2]};
  r.end = {deg_to_rad(c.end[0]), deg_to_rad(c.end[1]), c.end[2]};
  return r;
}

constexpr Saturation kAllowed = Saturation::allowed;
constexpr Saturation kAvoid = Saturation::avoid;

// Drawn from the workspace sweep (bench/workspace_sweep.cpp, seed 1).
const std::vector<Case> kCases = {
    {{61.39, 53.55, 1.17}, {29.63, 27.84, 0.79}, kAllowed},     // three axes
    {{-171.66, 49.56, 0.63}, {-149.53, 25.91, 0.92}, kAllowed},
    {{-142.32, 36.81, 1.06}, {-98.19, 44.78, 1.31}, kAvoid},
    {{30.28, 40.13, 0.76}, {12.03, 50.59, 1.35}, kAllowed},
    {{-72.39, 52.99, 1.07}, {-31.37, 77.17, 1.07}, kAllowed},   // slew and luff
    {{147.47, 33.03, 1.32}, {203.74, 15.73, 1.32}, kAllowed},
    {{-143.28, 76.95, 0.67}, {-165.09, 25.43, 0.67}, kAllowed},
    {{155.16, 52.48, 1.34}, {199.55, 52.48, 1.34}, kAllowed},   // slew only
    {{-90.63, 42.48, 1.31}, {-73.30, 42.48, 1.31}, kAvoid},
    {{-143.49, 53.02, 1.41}, {-91.91, 53.02, 1.41}, kAllowed},
    {{-67.22, 49.10, 0.94}, {-67.22, 29.92, 0.94}, kAllowed},   // luff only
    {{-71.51, 65.23, 0.65}, {-71.51, 52.61, 0.65}, kAvoid},
    {{86.74, 34.41, 0.70}, {86.74, 78.81, 0.70}, kAllowed},
    {{-95.90, 20.95, 1.07}, {-95.90, 42.17, 1.07}, kAllowed},
    {{12.4, 74.4, 0.96}, {12.4, 74.4, 0.93}, kAvoid},          // hoist only
    {{-100.0, 19.8, 0.97}, {-100.0, 19.8, 0.60}, kAllowed},
    {{141.5, 64.4, 1.15}, {141.5, 64.4, 0.54}, kAllowed},
    {{158.09, 65.60, 1.22}, {159.27, 65.60, 1.22}, kAllowed},   // 1-3 deg
    {{-11.74, 32.49, 1.33}, {-10.60, 33.87, 1.33}, kAvoid},
    {{40.66, 42.75, 1.25}, {38.80, 39.87, 1.25}, kAllowed},
    {{145.21, 22.77, 1.02}, {142.38, 22.77, 1.02}, kAllowed},
};

TEST(Workspace, EveryCaseMeetsItsTolerancesWhenFlownAgain) {
  ASSERT_GE(kCases.size(), 20u);
  for (const Case& c : kCases) {
    const ManeuverRequest r = request(c);
    const ManeuverResult res = optimize(r);
    SCOPED_TRACE(testing::Message() << "from (" << c.start[0] << ", " << c.start[1] << ", "
                                    << c.start[2] << ") to (" << c.end[0] << ", " << c.end[1]
                                    << ", " << c.end[2] << "): " << res.solver.stop_reason);
    EXPECT_TRUE(res.solver.feasible);
    EXPECT_TRUE(res.solver.violations.empty());
    EXPECT_LE(res.duration_s, time_horizon_s(r));
    EXPECT_GE(res.duration_s, kinematic_lower_bound_s(r));
    EXPECT_LE(res.duration_s, duration_yardstick_s(r));
    // The plan flown again on the request's (servo) model: the tolerances themselves.
    const ManeuverMetrics m = evaluate_plan(r, res.plan, r.model);
    ASSERT_TRUE(m.completed);
    EXPECT_LE(m.residual_of_peak_pct, r.residual_tolerance_pct);
    for (int a = 0; a < kAxisCount; ++a) {
      const double tol = a == 2 ? r.cable_tolerance_m : r.position_tolerance_rad;
      EXPECT_LE(m.held_joint_error[a], tol) << axis_name(static_cast<Axis>(a));
      EXPECT_LE(std::abs(m.final_joint_error[a]), tol) << axis_name(static_cast<Axis>(a));
    }
    // Under avoid every commanded rate stays within the linear range.
    if (r.saturation == Saturation::avoid) {
      for (int a = 0; a < kAxisCount; ++a) {
        if (!res.plan.axis[a].active) continue;
        const double d = res.plan.axis[a].requested_distance;
        EXPECT_LE(m.peak_command_rate[a],
                  speed_limit(r, static_cast<Axis>(a), d) * (1.0 + 1e-9));
      }
    }
  }
}

TEST(Workspace, ALargerBoundNeverGivesALongerManeuver) {
  for (const Case& c : {kCases[0], kCases[4], kCases[10], kCases[17]}) {
    ManeuverRequest r = request(c);
    const ManeuverResult free = optimize(r);
    ASSERT_TRUE(free.solver.feasible);
    double previous = free.duration_s;
    for (double bound : {kMaxTimeHorizon_s, 2.0 * free.duration_s, 1.25 * free.duration_s,
                         free.duration_s + 0.01}) {
      r.max_duration_s = bound;
      const ManeuverResult res = optimize(r);
      EXPECT_TRUE(res.solver.feasible) << bound;
      EXPECT_GE(res.duration_s, previous - 1e-12) << bound;  // shrinking the bound
      EXPECT_LE(res.duration_s, bound);
      previous = res.duration_s;
    }
  }
}

TEST(Workspace, ABoundBelowTheShortestPlanIsReportedNotMet) {
  ManeuverRequest r = request(kCases[0]);
  const double shortest = optimize(r).duration_s;
  r.max_duration_s = 0.5 * (kinematic_lower_bound_s(r) + shortest);
  const ManeuverResult res = optimize(r);
  EXPECT_FALSE(res.solver.feasible);
  ASSERT_FALSE(res.solver.violations.empty());
}

// On its circle the tip's swing turns away from the slew's stop: the slew's own timing needs
// D + 0.5 T at 20 deg and D + 0.9 T at 5 deg (slew_pulse_train_test.cpp), beyond
// Y2 = max(D + 0.4 T, D / 2 + 0.6 T). A luff excursion of a degree or so lets the tip cut the
// chord, where the straight line's optimum applies (slew_luff_pulses.hpp).
TEST(Workspace, ASlewAloneLuffsOutAndBackToEndWithinY2) {
  for (const Case& c : {Case{{0.0, 45.0, 1.0}, {20.0, 45.0, 1.0}, kAllowed},
                        Case{{30.0, 60.0, 0.6}, {25.0, 60.0, 0.6}, kAllowed},
                        Case{{-90.6, 42.5, 1.31}, {-73.3, 42.5, 1.31}, kAvoid}}) {
    const ManeuverRequest r = request(c);
    const ManeuverResult res = optimize(r);
    const double d = requested_distance(r, Axis::slew);
    const double travel_s = std::abs(d) / yardstick_speed(r, Axis::slew, d);
    const double period_s = 2.0 * kPi * std::sqrt(c.start[2] / r.model.geometry.gravity_mps2);
    const double y2_s = std::max(travel_s + 0.4 * period_s, 0.5 * travel_s + 0.6 * period_s);
    SCOPED_TRACE(testing::Message() << "slew " << c.start[0] << " -> " << c.end[0] << ": "
                                    << res.duration_s << " s, Y2 " << y2_s << " s");
    EXPECT_TRUE(res.solver.feasible);
    EXPECT_LE(res.duration_s, y2_s);
    EXPECT_TRUE(res.plan.axis[static_cast<int>(Axis::luff)].active);
    // Flown again: the luff is back where it started and holds there.
    const ManeuverMetrics m = evaluate_plan(r, res.plan, r.model);
    ASSERT_TRUE(m.completed);
    EXPECT_LE(m.residual_of_peak_pct, r.residual_tolerance_pct);
    EXPECT_LE(m.held_joint_error[static_cast<int>(Axis::luff)], r.position_tolerance_rad);
    EXPECT_LE(m.held_joint_error[static_cast<int>(Axis::slew)], r.position_tolerance_rad);
  }
}

TEST(Workspace, ALongSlewUnderAvoidCannotBeHeldInTimeAndSaysSo) {
  // Slew 0 -> 180 deg within the linear range: the slew servo's speed loop follows at 0.972 of
  // the command, so its integral path winds up ~3 deg, beyond the 1.36 deg its dead-zone holds,
  // and only the amplifier's saturation (drain spikes, not allowed here) drains it faster than
  // the slow position mode (0.088 1/s) does: the joint creeps for tens of seconds
  // (docs/optimizer.md, "What the servo model allows").
  ManeuverRequest r;
  r.saturation = Saturation::avoid;
  r.start = {0.0, deg_to_rad(50.0), 1.0};
  r.end = {deg_to_rad(180.0), deg_to_rad(50.0), 1.0};
  const ManeuverResult res = optimize(r);
  EXPECT_FALSE(res.solver.feasible);
  bool names_slew_hold = false;
  for (const std::string& v : res.solver.violations) {
    names_slew_hold = names_slew_hold || v.rfind("held_joint_error.slew", 0) == 0;
  }
  EXPECT_TRUE(names_slew_hold);
  const ManeuverMetrics m = evaluate_plan(r, res.plan, r.model);
  EXPECT_GT(m.held_joint_error[0], r.position_tolerance_rad);
}

}  // namespace
}  // namespace swingfree
