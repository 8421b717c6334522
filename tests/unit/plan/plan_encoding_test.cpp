// Properties of the search space over seeded random box points: every point decodes to a valid
// bang-coast-bang plan that reaches its distance with continuous rates.
#include "swingfree/plan/plan_encoding.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "paper_case.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree {
namespace {

constexpr unsigned kSeed = 20240517;
constexpr int kPoints = 500;

ManeuverRequest three_axis(Saturation saturation) {
  ManeuverRequest r = test::paper_case(paper_servo_model(), saturation, 8.0);
  r.start = {deg_to_rad(-20.0), deg_to_rad(40.0), 1.2};
  r.end = {deg_to_rad(50.0), deg_to_rad(70.0), 0.95};
  r.objective = Objective::min_time;
  return r;
}

void check_plan(const ManeuverRequest& r, const PlanEncoding& enc, const ManeuverPlan& plan,
                double time_limit_s) {
  for (int i = 0; i < kAxisCount; ++i) {
    const Axis a = static_cast<Axis>(i);
    const AxisManeuver& m = plan.of(a);
    ASSERT_EQ(m.active, axis_moves(r, a));
    if (!m.active) continue;
    const BangCoastBang& b = m.profile;
    ASSERT_TRUE(b.valid()) << axis_name(a);
    EXPECT_GE(b.coast_s(), -1e-12);
    EXPECT_LE(b.tf_s, time_limit_s + 1e-12);
    EXPECT_NEAR(b.distance, m.requested_distance, enc.offset_range(a) + 1e-12);
    const RateProfile p = b.to_rate_profile();
    ASSERT_TRUE(std::is_sorted(p.knot_times_s().begin(), p.knot_times_s().end()));
    // The commanded distance is reached at tf and kept.
    EXPECT_NEAR(p.integral_to(b.tf_s), b.distance, 1e-9 * std::abs(b.distance) + 1e-12);
    EXPECT_NEAR(p.integral_to(b.tf_s + 5.0), b.distance, 1e-9 * std::abs(b.distance) + 1e-12);
    // Continuous rate wherever the pulses have width: across each knot a change of at most
    // the steepest slope times 2 eps.
    const double eps = 1e-7;
    if (b.tp1_s > 1e-3 && b.tp2_s > 1e-3) {
      const double slope = std::abs(b.peak_rate()) / std::min(b.tp1_s, b.tp2_s);
      for (double t : {0.0, b.tp1_s, b.tf_s - b.tp2_s, b.tf_s}) {
        const double jump = std::abs(p.rate_at(t + eps) - p.rate_at(t - eps));
        EXPECT_LE(jump, 2.0 * eps * slope * 1.01) << t;
      }
    }
    if (r.saturation == Saturation::avoid) {
      EXPECT_LE(std::abs(b.peak_rate()), speed_limit(r, a, b.distance) * (1.0 + 1e-9));
      EXPECT_LT(std::abs(b.peak_rate()),
                std::abs(servo_saturated_joint_speed(r.model.actuators.of(a), b.distance > 0)) *
                    (a == Axis::hoist ? r.model.geometry.drum_radius_m : 1.0));
    }
  }
}

TEST(PlanEncoding, EveryBoxPointIsAValidPlan) {
  for (Saturation sat : {Saturation::allowed, Saturation::avoid}) {
    const ManeuverRequest r = three_axis(sat);
    const PlanEncoding enc(r, /*free_distance=*/true);
    ASSERT_EQ(enc.dimension(), 12);
    std::mt19937 rng(kSeed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> x(12);
    for (int k = 0; k < kPoints; ++k) {
      for (double& v : x) v = k == 0 ? 0.0 : (k == 1 ? 1.0 : u(rng));  // corners too
      check_plan(r, enc, enc.decode(x.data(), time_horizon_s(r)), time_horizon_s(r));
    }
  }
}

// At the largest pulse sum the pulses fill the duration: no coast, and the first pulse's end
// meets the second's start exactly instead of overlapping it by a rounding error (the knots of
// the rate profile stay in order).
TEST(PlanEncoding, PulsesThatFillTheDurationMeetWithoutOverlap) {
  const ManeuverRequest r = three_axis(Saturation::allowed);
  const PlanEncoding enc(r, /*free_distance=*/true);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(12);
  for (int k = 0; k < kPoints; ++k) {
    for (double& v : x) v = u(rng);
    for (int axis = 0; axis < 3; ++axis) x[4 * axis + 1] = 1.0;  // the largest pulse sum
    const ManeuverPlan plan = enc.decode(x.data(), time_horizon_s(r));
    check_plan(r, enc, plan, time_horizon_s(r));
    for (const AxisManeuver& m : plan.axis) {
      // Without a peak limit the largest pulse sum is tf itself.
      EXPECT_GE(m.profile.coast_s(), 0.0);
      EXPECT_LE(m.profile.coast_s(), 1e-12 * m.profile.tf_s);
    }
  }
}

TEST(PlanEncoding, EncodeInvertsDecode) {
  const ManeuverRequest r = three_axis(Saturation::avoid);
  const PlanEncoding enc(r, true);
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::vector<double> x(12);
  for (int k = 0; k < 100; ++k) {
    for (double& v : x) v = u(rng);
    const std::vector<double> back = enc.encode(enc.decode(x.data(), 7.0), 7.0);
    for (int i = 0; i < 12; ++i) EXPECT_NEAR(back[i], x[i], 1e-9) << i;
  }
}

TEST(PlanEncoding, FixedDistanceAxesCommandTheRequest) {
  const ManeuverRequest r = test::paper_case(paper_servo_model(), Saturation::allowed, 4.7);
  const PlanEncoding enc(r, false);
  ASSERT_EQ(enc.dimension(), 6);  // slew and luff only: the cable length does not change
  const std::vector<double> x(6, 0.3);
  const ManeuverPlan plan = enc.decode(x.data(), 4.7);
  EXPECT_FALSE(plan.of(Axis::hoist).active);
  EXPECT_DOUBLE_EQ(plan.of(Axis::slew).profile.distance, deg_to_rad(40.0));
  EXPECT_DOUBLE_EQ(plan.of(Axis::luff).profile.distance, deg_to_rad(-30.0));
}

TEST(PlanEncoding, DeadZoneShortfallMatchesTheServoAlgebra) {
  // Slew servo (Table 2): it stops once ki*e + Vb falls to Vdz, e = (0.35 + 0.33) / 0.005 motor
  // degrees, i.e. 1.36 joint degrees with N = 100. The luff has no dead-zone: no shortfall.
  const ManeuverRequest r = test::paper_case(paper_servo_model(), Saturation::allowed, 4.7);
  EXPECT_NEAR(rad_to_deg(dead_zone_shortfall(r, Axis::slew, 1.0)), 1.36, 1e-9);
  EXPECT_NEAR(dead_zone_shortfall(r, Axis::luff, -1.0), 0.0, 1e-12);
  const ManeuverRequest ideal = test::paper_case(paper_ideal_model(), Saturation::allowed, 4.7);
  EXPECT_EQ(dead_zone_shortfall(ideal, Axis::slew, 1.0), 0.0);
}

}  // namespace
}  // namespace swingfree
