// The shaped speed step: its knots move the commanded distance, its duration is the one its
// fields say, and with levels 1/2 and level steps of half a period it leaves a linear pendulum
// still whatever the coast — checked against an independent integration of the linear
// pendulum x'' + w^2 x = -a(t) (docs/linear-model.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "swingfree/sim/shaped_step.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

// Residual amplitude sqrt(x^2 + (x'/w)^2) after the profile ends, of the linear pendulum driven by
// the profile's acceleration (its slope), by the exact solution on each linear piece: constant
// acceleration a over dt moves the oscillator's centre to -a/w^2.
double linear_residual(const RateProfile& p, double omega) {
  double x = 0.0, v = 0.0;
  const auto& t = p.knot_times_s();
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    const double dt = t[k + 1] - t[k];
    if (dt <= 0.0) continue;
    const double a = p.segment_at(0.5 * (t[k] + t[k + 1])).slope;
    const double centre = -a / (omega * omega);
    const double c = std::cos(omega * dt), s = std::sin(omega * dt);
    const double x0 = x - centre;
    x = centre + x0 * c + v / omega * s;
    v = -x0 * omega * s + v * c;
  }
  return std::hypot(x, v / omega);
}

ShapedStep zero_vibration_step(double distance, double speed, double period) {
  ShapedStep s;
  s.speed = speed;
  s.first_s = s.last_s = 0.5 * period;
  s.ramp_s = 0.04;
  s.distance = distance;
  return s;
}

TEST(ShapedStep, KnotsMoveTheCommandedDistanceInTheDurationItsFieldsSay) {
  ShapedStep s = zero_vibration_step(deg_to_rad(-40.0), deg_to_rad(13.0), 2.006);
  s.first_level = 0.4;
  s.last_level = 0.6;
  s.hold_s = 0.3;
  ASSERT_TRUE(s.valid());
  const RateProfile p = s.to_rate_profile();
  EXPECT_NEAR(p.integral_to(p.end_time_s()), s.distance, 1e-15);
  EXPECT_DOUBLE_EQ(p.end_time_s(), s.tf_s());
  // Travel at speed plus what the lower levels lose, plus the last ramp and the hold.
  EXPECT_NEAR(s.tf_s(), 40.0 / 13.0 + 0.6 * 1.003 + 0.4 * 1.003 + 0.04 + 0.3, 1e-12);
  EXPECT_EQ(p.rate_at(s.tf_s() - 0.1), 0.0);  // held at zero
  EXPECT_LT(p.rate_at(1.5), 0.0);             // moving in the distance's direction
}

// Both levels 1 make a plain speed step: the level steps are part of the coast, so their lengths
// change nothing, even when one is longer than the whole move (2.5 s against 1.54 s); the knots
// stay in order and the move takes distance / speed + one ramp.
TEST(ShapedStep, APlainSpeedStepIsTheSameForAnyStepLength) {
  const double speed = deg_to_rad(13.0), distance = deg_to_rad(20.0);
  ShapedStep shortest = zero_vibration_step(distance, speed, 0.08);  // steps one ramp long
  shortest.first_level = shortest.last_level = 1.0;
  for (double step_s : {0.04, 0.3, 1.003, 2.5}) {
    for (bool first : {false, true}) {
      ShapedStep plain = shortest;
      (first ? plain.first_s : plain.last_s) = step_s;
      ASSERT_TRUE(plain.valid()) << step_s;
      const RateProfile p = plain.to_rate_profile();
      const std::vector<double>& t = p.knot_times_s();
      ASSERT_TRUE(std::is_sorted(t.begin(), t.end())) << step_s;
      EXPECT_NEAR(plain.tf_s(), distance / speed + 0.04, 1e-12) << step_s;
      EXPECT_DOUBLE_EQ(p.end_time_s(), plain.tf_s()) << step_s;
      EXPECT_NEAR(p.integral_to(p.end_time_s()), distance, 1e-15) << step_s;
      for (double time = 0.0; time < plain.tf_s() + 0.1; time += 0.01) {
        EXPECT_NEAR(p.rate_at(time), shortest.to_rate_profile().rate_at(time), 1e-12) << time;
      }
    }
  }
}

TEST(ShapedStep, ZeroVibrationLevelsLeaveTheLinearPendulumStillForAnyCoast) {
  const double period = 2.006, omega = 2.0 * kPi / period, speed = deg_to_rad(13.0);
  for (double distance_deg : {20.0, 33.3, 40.0, 97.0, 180.0}) {
    const ShapedStep shaped = zero_vibration_step(deg_to_rad(distance_deg), speed, period);
    ShapedStep plain = shaped;  // a speed step with the same ramps and no shaping
    plain.first_level = plain.last_level = 1.0;
    const double r_shaped = linear_residual(shaped.to_rate_profile(), omega);
    const double r_plain = linear_residual(plain.to_rate_profile(), omega);
    // The two halves of each step cancel exactly (to rounding); an unshaped step leaves up to
    // 2 v / w of amplitude.
    EXPECT_LT(r_shaped, 1e-12 * r_plain + 1e-15) << distance_deg;
    EXPECT_GT(r_plain, 0.01 * speed / omega) << distance_deg;
    // And it takes distance / speed + T/2 + one ramp.
    EXPECT_NEAR(shaped.tf_s(), deg_to_rad(distance_deg) / speed + 0.5 * period + 0.04, 1e-12);
  }
}

}  // namespace
}  // namespace swingfree
