// The speed-limited optimum (reference_duration.hpp) against what is known of the linear
// pendulum with a speed-limited suspension point, and its rate histories flown on an independent
// integration of the pendulum.
#include "swingfree/plan/reference_duration.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace swingfree {
namespace {

constexpr double kG = 9.81;

double period_s(double cable_m) { return 2.0 * kPi * std::sqrt(cable_m / kG); }

struct Flight {
  double travel_s{0.0};       // integral of the rate fraction
  double residual_rad{0.0};   // swing amplitude after the move
  double peak_rad{0.0};       // largest swing during the move
};

// The rate history flown on L theta'' + 2 L' theta' + g theta = -a, a the suspension's
// acceleration (speed limit 1 m/s). Written as d/dt (L^2 theta') = -L (g theta + a) and
// integrated with a semi-implicit Euler step 50 times finer than the history, the rate steps
// applied as kicks to L theta' (a formulation and integrator of its own).
Flight fly(const SpeedLimitedOptimum& opt, const CableRamp& cable) {
  Flight f;
  const int sub = 50;
  const double dt = opt.interval_s / sub;
  double theta = 0.0, momentum = 0.0;  // momentum = L^2 theta'
  double previous_rate = 0.0, t = 0.0;
  const auto step_to = [&](double rate) {
    const double length = cable.length_at_m(t);
    momentum -= length * (rate - previous_rate);  // L^2 dtheta' = -L dv
    previous_rate = rate;
  };
  for (double u : opt.rate_fraction) {
    step_to(u);
    f.travel_s += u * opt.interval_s;
    for (int s = 0; s < sub; ++s) {
      const double length = cable.length_at_m(t + 0.5 * dt);
      momentum -= dt * length * kG * theta;
      theta += dt * momentum / (length * length);
      t += dt;
      f.peak_rad = std::max(f.peak_rad, std::abs(theta));
    }
  }
  step_to(0.0);
  const double length = cable.length_at_m(t);
  const double omega = std::sqrt(kG / length);
  f.residual_rad = std::hypot(theta, momentum / (length * length) / omega);
  return f;
}

// For D <= T the optimum is (D + T) / 2: two full-speed pulses of D/2 half a period apart
// cancel each other's swing, and nothing shorter can (the swing of a pulse train of total length
// D inside a window shorter than that does not vanish).
TEST(ReferenceDuration, ShortMovesTakeTwoPulsesHalfAPeriodApart) {
  const double period = period_s(1.0);
  for (double d_over_t : {0.1, 0.4, 0.7, 1.0}) {
    const double travel = d_over_t * period;
    const SpeedLimitedOptimum opt = speed_limited_optimum(travel, CableRamp{}, kG);
    std::printf("D = %.2f T: %.4f s, analytic %.4f s\n", d_over_t, opt.duration_s,
                0.5 * (travel + period));
    // Resolution: rates are constant on 1000 steps (at most a few ms here) and the bisection
    // stops within 1 ms; the discrete program can only be slower than the continuous one.
    EXPECT_NEAR(opt.duration_s, 0.5 * (travel + period), 2.0 * opt.interval_s + 1e-3);
    EXPECT_GE(opt.duration_s, 0.5 * (travel + period) - 1e-3);
  }
}

// A full-speed move of a whole number of periods ends at rest: the optimum is the travel time.
TEST(ReferenceDuration, WholePeriodsNeedNoExtraTime) {
  for (int periods : {1, 2, 5}) {
    const double travel = periods * period_s(1.0);
    EXPECT_NEAR(speed_limited_optimum(travel, CableRamp{}, kG).duration_s, travel, 1e-9);
  }
}

// Between the travel time and the unity-magnitude zero-vibration shaper's D + T/3 (rate steps at
// 0, T/6, T/3 with signs +, -, +), which is one feasible history; above one period the excess
// peaks near D = 1.15 T.
TEST(ReferenceDuration, ExcessLiesBetweenZeroAndTheZvShapers) {
  const double period = period_s(1.0);
  double worst = 0.0, worst_at = 0.0;
  for (double d_over_t = 1.0; d_over_t <= 3.0; d_over_t += 0.05) {
    const double travel = d_over_t * period;
    const double excess = speed_limited_optimum(travel, CableRamp{}, kG).duration_s - travel;
    EXPECT_GE(excess, -1e-9) << d_over_t;
    EXPECT_LE(excess, period / 3.0 + 1e-3) << d_over_t;
    if (excess > worst) worst = excess, worst_at = d_over_t;
  }
  std::printf("largest excess %.3f T at D = %.2f T\n", worst / period, worst_at);
  EXPECT_GT(worst, 0.25 * period);
  EXPECT_NEAR(worst_at, 1.15, 0.1);
}

// The optimal histories are flyable: on an independent integration they travel D and leave the
// pendulum at rest, on a fixed cable, a lengthening one and a shortening one.
TEST(ReferenceDuration, RateHistoriesLeaveThePendulumAtRest) {
  const CableRamp cables[] = {{1.0, 1.0, 0.0}, {0.6, 1.2, 0.25}, {1.2, 0.6, 0.25}};
  for (const CableRamp& cable : cables) {
    for (double travel : {0.8, 2.96, 5.3}) {
      const SpeedLimitedOptimum opt = speed_limited_optimum(travel, cable, kG);
      const Flight f = fly(opt, cable);
      std::printf("cable %.1f->%.1f m, D %.2f s: %.3f s, travel %.6f s, residual %.2e of peak\n",
                  cable.start_m, cable.end_m, travel, opt.duration_s, f.travel_s,
                  f.residual_rad / f.peak_rad);
      // The optimum is accepted once it travels within 1e-6 of D (reference_duration.cpp).
      EXPECT_NEAR(f.travel_s, travel, 1e-6 * travel);
      // The integrators differ at O(dt): a few 1e-4 of the peak.
      EXPECT_LT(f.residual_rad, 2e-3 * f.peak_rad);
      for (double u : opt.rate_fraction) {
        EXPECT_GE(u, 0.0);
        EXPECT_LE(u, 1.0);
      }
    }
  }
}

// A lengthening cable swings slower: the optimum lies between those of the fixed short and the
// fixed long cable, here for a short move where those are (D + T)/2.
TEST(ReferenceDuration, HoistingLiesBetweenTheFixedCables) {
  const double travel = 0.8;
  const double short_s = speed_limited_optimum(travel, CableRamp{0.6, 0.6, 0.0}, kG).duration_s;
  const double long_s = speed_limited_optimum(travel, CableRamp{1.2, 1.2, 0.0}, kG).duration_s;
  for (const CableRamp& cable : {CableRamp{0.6, 1.2, 0.25}, CableRamp{1.2, 0.6, 0.25}}) {
    const double s = speed_limited_optimum(travel, cable, kG).duration_s;
    EXPECT_GT(s, short_s);
    EXPECT_LT(s, long_s);
  }
}

// The paper's case: slew 40 deg at 13.5 deg/s (D = 2.96 s) and luff 30 deg, 1 m cable.
TEST(ReferenceDuration, ThePaperCase) {
  ManeuverRequest r;
  r.start = {0.0, deg_to_rad(65.0), 1.0};
  r.end = {deg_to_rad(40.0), deg_to_rad(35.0), 1.0};
  r.model = paper_servo_model();
  const double reference = reference_duration_s(r);
  const double travel = deg_to_rad(40.0) / yardstick_speed(r, Axis::slew, 1.0);
  std::printf("paper case: D %.3f s, reference %.3f s\n", travel, reference);
  EXPECT_GT(reference, travel);
  EXPECT_LT(reference, travel + period_s(1.0) / 3.0);
}

}  // namespace
}  // namespace swingfree
