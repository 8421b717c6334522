// min_time across the workspace with default options: a fixed set of maneuvers of every kind
// (three axes, slew and luff, slew only, luff only, hoist only, 1-3 deg moves; both saturation
// modes), each within the yardstick Y (duration_yardstick_s) and checked by flying its plan
// again rather than by trusting the solver's flag; a larger max_duration never gives a longer
// maneuver; plans start at once, and delayed they fly the same; a slew alone raises the luff and
// lowers it again to end within Y2, a little above the
// straight line's optimum; a maneuver whose first solves miss Y2 is solved again on other paths
// and ends within it; long slews whose servo's error only its slow mode drains at zero command
// (under saturation: avoid) overshoot and come back instead of waiting for it, though their
// servo alone cannot come to rest within Y2, and under allowed the longest slew alone drains it
// with spikes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "swingfree/plan/optimizer.hpp"
#include "swingfree/plan/plan_evaluation.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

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

// The crane rests in equilibrium until its first command, so a plan delayed by whole command
// samples flies the same maneuver, later: the min_time plans start at once (a solve that leaves
// its first pulse late has its plan shifted earlier; docs/optimizer.md, "Started at once").
TEST(Workspace, PlansStartAtOnceAndADelayOnlyMovesTheirEnd) {
  for (const Case& c : {kCases[0], kCases[7], kCases[10]}) {
    const ManeuverRequest r = request(c);
    const ManeuverResult res = optimize(r);
    ASSERT_TRUE(res.solver.feasible);
    const double sample_s = 1.0 / r.sample_hz, delay_s = 25.0 * sample_s;
    double first_move_s = std::numeric_limits<double>::infinity();
    ManeuverPlan delayed = res.plan;
    for (int a = 0; a < kAxisCount; ++a) {
      if (!res.plan.axis[a].active) continue;
      const RateProfile command = res.plan.axis[a].to_rate_profile();
      std::vector<double> t{0.0}, v{0.0};
      for (std::size_t k = 0; k < command.knot_rates().size(); ++k) {
        if (command.knot_rates()[k] != 0.0 && k > 0) {
          first_move_s = std::min(first_move_s, command.knot_times_s()[k - 1]);
        }
        t.push_back(command.knot_times_s()[k] + delay_s);
        v.push_back(command.knot_rates()[k]);
      }
      delayed.axis[a].basis = Basis::piecewise_linear;
      delayed.axis[a].knots = RateProfile(t, v);
    }
    EXPECT_LT(first_move_s, sample_s);
    EXPECT_NEAR(delayed.duration_s(), res.plan.duration_s() + delay_s, 1e-9);
    const ManeuverMetrics now = evaluate_plan(r, res.plan, r.model);
    const ManeuverMetrics later = evaluate_plan(r, delayed, r.model);
    ASSERT_TRUE(now.completed && later.completed);
    EXPECT_NEAR(later.residual_of_peak_pct, now.residual_of_peak_pct, 1e-6);
    for (int a = 0; a < kAxisCount; ++a) {
      EXPECT_NEAR(later.held_joint_error[a], now.held_joint_error[a], 1e-9);
      EXPECT_NEAR(later.final_joint_error[a], now.final_joint_error[a], 1e-9);
    }
  }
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
    EXPECT_NEAR(second_duration_yardstick_s(r), y2_s, 1e-9);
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

// A 41 deg slew on a short cable whose fastest coast trades the slew's creep against the swing:
// with the joints' residual rows weighted as the swing samples that solve settles with the slew
// held 0.125 deg off (0.1 deg allowed), and a slower coast's plan takes 3.53 s, above Y2
// (3.43 s). Solved again on other paths (the joints' rows weighted heavier) it meets every
// tolerance within Y2 (docs/optimizer.md, "Solving again on other paths").
TEST(Workspace, AMissOfY2IsSolvedAgainOnAnotherPath) {
  const ManeuverRequest r = request({{55.64, 54.57, 0.57}, {14.81, 54.57, 0.57}, kAllowed});
  const ManeuverResult res = optimize(r);
  SCOPED_TRACE(testing::Message() << res.duration_s << " s, Y2 " << second_duration_yardstick_s(r)
                                  << " s; " << res.solver.global_algorithm);
  ASSERT_TRUE(res.solver.feasible) << res.solver.stop_reason;
  EXPECT_LE(res.duration_s, second_duration_yardstick_s(r));
  const ManeuverMetrics m = evaluate_plan(r, res.plan, r.model);
  ASSERT_TRUE(m.completed);
  EXPECT_LE(m.residual_of_peak_pct, r.residual_tolerance_pct);
  for (Axis a : {Axis::slew, Axis::luff}) {
    EXPECT_LE(m.held_joint_error[static_cast<int>(a)], r.position_tolerance_rad);
  }
}

// A plan with every axis' command ending where it last moves, and how long the latest one waited
// at zero command before tf.
struct WithoutWait {
  ManeuverPlan plan;
  double wait_s{0.0};
};

WithoutWait without_final_wait(const ManeuverPlan& plan) {
  WithoutWait out{plan, 0.0};
  double moving_end_s = 0.0;
  for (int a = 0; a < kAxisCount; ++a) {
    if (!plan.axis[a].active) continue;
    const RateProfile command = plan.axis[a].to_rate_profile();
    const std::vector<double>& t = command.knot_times_s();
    const std::vector<double>& v = command.knot_rates();
    std::size_t last = 0;  // the first knot of the final run of zero rates
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (v[k] != 0.0) last = k + 1;
    }
    out.plan.axis[a].basis = Basis::piecewise_linear;
    out.plan.axis[a].knots = RateProfile(std::vector<double>(t.begin(), t.begin() + last + 1),
                                         std::vector<double>(v.begin(), v.begin() + last + 1));
    moving_end_s = std::max(moving_end_s, t[last]);
  }
  out.wait_s = plan.duration_s() - moving_end_s;
  return out;
}

TEST(Workspace, ALongSlewUnderAvoidOvershootsAndComesBackInsteadOfWaiting) {
  // Slew 0 -> 180 deg within the linear range: the slew servo's speed loop follows at 0.972 of
  // the command, so its integral path winds up ~3 deg, beyond the 1.36 deg its dead-zone holds,
  // and at zero command only the slow position mode (0.088 1/s) drains it: waiting for it, the
  // plan of the shaped steps alone ends far beyond the yardstick. The default plan overshoots and
  // comes back instead: commanding against the move drains about 0.03 of every degree commanded
  // back, so the servo's error ends inside its rest band where the command ends (docs/
  // optimizer.md, "What the servo model allows"). Checked by flying the plan again.
  ManeuverRequest r;
  r.saturation = Saturation::avoid;
  r.start = {0.0, deg_to_rad(50.0), 1.0};
  r.end = {deg_to_rad(180.0), deg_to_rad(50.0), 1.0};
  const ManeuverResult res = optimize(r);
  ASSERT_TRUE(res.solver.feasible) << res.solver.stop_reason;
  EXPECT_LE(res.duration_s, time_horizon_s(r));
  const ManeuverMetrics m = evaluate_plan(r, res.plan, r.model);
  ASSERT_TRUE(m.completed);
  EXPECT_LE(m.residual_of_peak_pct, r.residual_tolerance_pct);
  EXPECT_LE(m.held_joint_error[0], r.position_tolerance_rad);
  EXPECT_LE(std::abs(m.final_joint_error[0]), r.position_tolerance_rad);
  // The command runs back against the move, both ways within the linear range: each direction's
  // own limit on the knots, and the flown peak within the larger of the two (the return runs at
  // the speed back, above the speed forward: the one limit of a plan that never turns no longer
  // bounds it).
  const RateProfile slew = res.plan.axis[0].to_rate_profile();
  const auto [lowest, highest] =
      std::minmax_element(slew.knot_rates().begin(), slew.knot_rates().end());
  const double back_limit = speed_limit(r, Axis::slew, -1.0);
  EXPECT_LT(*lowest, -0.5 * back_limit);
  EXPECT_GE(*lowest, -back_limit * (1.0 + 1e-12));
  EXPECT_LE(*highest, speed_limit(r, Axis::slew, 1.0) * (1.0 + 1e-12));
  EXPECT_LE(m.peak_command_rate[0],
            std::max(back_limit, speed_limit(r, Axis::slew, 1.0)) * (1.0 + 1e-12));
  // Flown on the servo alone, the command's end leaves the error beyond the band the servo
  // rests in by no more than the joint may still creep: held within a tolerance either side
  // from tf + T, it creeps at most two tolerances from then, and by then the slow mode has done
  // 1 - exp(-rate T) of its creep.
  const ServoParams& servo = r.model.actuators.of(Axis::slew);
  double start_error = 0.0;
  ServoRestBand band;
  ASSERT_TRUE(servo_rest_position_error(servo, &start_error));
  ASSERT_TRUE(servo_rest_band(servo, &band));
  const double tolerance = r.position_tolerance_rad * servo.gear_ratio;
  const double may_creep = 2.0 * tolerance /
                           std::exp(-servo_slow_mode(servo).rate_per_s * longest_period_s(r));
  const auto beyond_band = [&](const RateProfile& command) {
    const double e = servo_end_position_error_rad(servo, command, start_error);
    return std::max({0.0, e - band.hi_rad, band.lo_rad - e});
  };
  EXPECT_LE(beyond_band(slew), may_creep);
  // The shaped steps alone wait for the slow mode instead: where their motion ends the error is
  // far beyond what may creep, and the wait makes their plan the longer.
  ManeuverRequest waiting = r;
  waiting.basis = Basis::shaped_step;
  const ManeuverResult waited = optimize(waiting);
  ASSERT_TRUE(waited.solver.feasible);
  EXPECT_LE(waited.duration_s, time_horizon_s(r));
  const WithoutWait rushed = without_final_wait(waited.plan);
  EXPECT_GT(beyond_band(rushed.plan.axis[0].to_rate_profile()), may_creep);
  // Flown without its wait, that plan leaves the slew creeping beyond its tolerance: the wait is
  // what holds it.
  const ManeuverMetrics rushed_m = evaluate_plan(r, rushed.plan, r.model);
  ASSERT_TRUE(rushed_m.completed);
  EXPECT_GT(rushed_m.held_joint_error[0], r.position_tolerance_rad);
  std::printf("overshoot and return: %.2f s; waiting for the slow mode: %.2f s, of which %.2f s "
              "waiting (yardstick %.2f s)\n",
              res.duration_s, waited.duration_s, rushed.wait_s, duration_yardstick_s(r));
  EXPECT_LT(res.duration_s, waited.duration_s);
}

// Why the long slews under avoid still end beyond Y2: their servo alone, without the payload,
// cannot be brought to rest that soon. The fastest command is a forward leg at the linear-range
// speed, then a return at the speed back (the servo's linear part has real poles: leaving out its
// millisecond motor pole, a time-optimal command switches once); for each duration up to Y2 the
// return's length that leaves the joint at rest on its target is found by bisection, and in
// every case the joint would still creep across the hold window (from tf + T) by more than the
// two tolerances it may move there.
// Sweep seed 1's maneuver 19, a 98 deg slew on 1.26 m: Y2 8.94 s, within which it creeps at
// least 0.95 deg; the same search rests it from about 14.1 s, its plan (the swing cancelled too)
// takes 16.67 s.
TEST(Workspace, ALongSlewsServoAloneCannotRestWithinY2UnderAvoid) {
  const ManeuverRequest r = request({{159.06, 39.69, 1.26}, {256.84, 39.69, 1.26}, kAvoid});
  const ServoParams& servo = r.model.actuators.of(Axis::slew);
  double start_error = 0.0;
  ServoRestBand band;
  ASSERT_TRUE(servo_rest_position_error(servo, &start_error));
  ASSERT_TRUE(servo_rest_band(servo, &band));
  const double travel = requested_distance(r, Axis::slew);
  const double forward_rate = speed_limit(r, Axis::slew, 1.0);
  const double back_rate = -speed_limit(r, Axis::slew, -1.0);
  const double ramp_s = 0.02, period_s = longest_period_s(r);
  const double y2_s = second_duration_yardstick_s(r);
  // The joint where it comes to rest (the error clamped into the band) and its creep from
  // tf + T on, for a forward leg ending at switch_s and a return ending at end_s.
  struct Rest {
    double joint_rad;
    double creep_rad;
  };
  const auto rest_of = [&](double switch_s, double end_s) {
    const RateProfile command({0.0, ramp_s, switch_s - 0.5 * ramp_s, switch_s + 0.5 * ramp_s,
                               end_s - ramp_s, end_s},
                              {0.0, forward_rate, forward_rate, back_rate, back_rate, 0.0});
    const std::vector<double> e =
        servo_position_errors_rad(servo, command, start_error, {end_s, end_s + period_s});
    const double resting = std::clamp(e[0], band.lo_rad, band.hi_rad);
    const double commanded = forward_rate * (switch_s - 0.5 * ramp_s) +
                             back_rate * (end_s - switch_s - 0.5 * ramp_s);
    return Rest{commanded - (resting - start_error) / servo.gear_ratio,
                std::abs(e[1] - resting) / servo.gear_ratio};
  };
  double least_creep = 1e9;
  for (double end_s = travel / forward_rate + 0.1; end_s <= y2_s; end_s += 0.1) {
    // The switch that puts the resting joint on its target: later switches travel further.
    double lo = 0.5 * end_s, hi = end_s - 2.0 * ramp_s;
    if (rest_of(hi, end_s).joint_rad < travel) continue;  // cannot even reach it
    for (int k = 0; k < 50; ++k) {
      const double mid = 0.5 * (lo + hi);
      (rest_of(mid, end_s).joint_rad < travel ? lo : hi) = mid;
    }
    least_creep = std::min(least_creep, rest_of(hi, end_s).creep_rad);
  }
  std::printf("least creep across the hold window within Y2 (%.2f s): %.3f deg (may: %.3f)\n",
              y2_s, rad_to_deg(least_creep), rad_to_deg(2.0 * r.position_tolerance_rad));
  EXPECT_GT(least_creep, 2.0 * r.position_tolerance_rad);
}

// Under `saturation: allowed` the longest slews alone drain their servo's error with spikes
// instead of waiting for the slow mode (sweep seed 2, the 175 deg slew on 0.71 m). The spikes'
// kicks must cancel the stop's swing; with spikes whose plateau grew by whole command samples
// with their area the solve met no coast of either family here and the plan waited 22 s. Checked
// by flying the plan again: within every tolerance, no wait at its end, the peak command a spike
// far beyond the saturated speed, and within one period of the yardstick Y.
TEST(Workspace, TheLongestSlewAloneDrainsItsServoWithSpikesInsteadOfWaiting) {
  const ManeuverRequest r =
      request({{147.76358222394788, 59.780779733842792, 0.71303655816716849},
               {-26.887346406172099, 59.780779733842792, 0.71303655816716849}, kAllowed});
  const ManeuverResult res = optimize(r);
  SCOPED_TRACE(res.solver.global_algorithm);
  ASSERT_TRUE(res.solver.feasible);
  const ManeuverMetrics m = evaluate_plan(r, res.plan, r.model);
  ASSERT_TRUE(m.completed);
  EXPECT_LE(m.residual_of_peak_pct, r.residual_tolerance_pct);
  EXPECT_LE(m.held_joint_error[0], r.position_tolerance_rad);
  EXPECT_LE(std::abs(m.final_joint_error[0]), r.position_tolerance_rad);
  const double wait_s = without_final_wait(res.plan).wait_s;
  std::printf("%s: %.2f s, %.2f s waiting (yardstick %.2f s)\n", res.solver.stop_reason.c_str(),
              res.duration_s, wait_s, duration_yardstick_s(r));
  EXPECT_LT(wait_s, 0.1);
  const double saturated = servo_saturated_joint_speed(r.model.actuators.of(Axis::slew), false);
  EXPECT_GT(m.peak_command_rate[0], 5.0 * std::abs(saturated));
  const double period = pendulum_period_s(r.model.geometry, r.start.cable_m);
  EXPECT_LE(res.duration_s, duration_yardstick_s(r) + period);
}

}  // namespace
}  // namespace swingfree
