// The free pendulum: a fixed boom with ideal actuators at rest, the payload released from an
// initial swing. Checks the period against 2 pi sqrt(L/g) and the exact elliptic-integral value,
// energy conservation, planarity of a release in a tilted plane, and the conical pendulum.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim_test_support.hpp"
#include "swingfree/sim/payload.hpp"

namespace swingfree {
namespace {

using test::exact_pendulum_period_s;
using test::upward_zero_crossings_s;

constexpr double kCable_m = 1.0;

// A run of the free pendulum released at rest from the given swing angles.
RunLog free_swing(double tangential_rad, double radial_rad, double duration_s,
                  double sample_hz = SimulationOptions{}.sample_hz,
                  double max_step_s = SimulationOptions{}.max_step_s) {
  CraneModel model = paper_ideal_model();
  model.effects.initial_swing_tangential_rad = tangential_rad;
  model.effects.initial_swing_radial_rad = radial_rad;
  SimulationOptions options;
  options.duration_s = duration_s;
  options.sample_hz = sample_hz;
  options.max_step_s = max_step_s;
  const RunLog log =
      simulate_run(model, JointCommands{}, {0.3, deg_to_rad(50.0), kCable_m}, options);
  EXPECT_EQ(log.status, SimulationStatus::completed);
  return log;
}

// Mean period between the first and last upward zero crossing of a swing angle.
double measured_period_s(const RunLog& log, bool tangential) {
  const auto crossings = upward_zero_crossings_s(log.samples, [tangential](const Sample& s) {
    return tangential ? s.swing_tangential_rad : s.swing_radial_rad;
  });
  EXPECT_GE(crossings.size(), 5u);
  return (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
}

TEST(FreePendulum, SmallAmplitudePeriodIsTwoPiSqrtLOverG) {
  const CraneGeometry g{};
  const double small_period_s = 2.0 * kPi * std::sqrt(kCable_m / g.gravity_mps2);
  ASSERT_DOUBLE_EQ(pendulum_period_s(g, kCable_m), small_period_s);
  // 0.5 deg: the amplitude correction theta0^2/16 is 5e-6, far inside the 0.1 % requirement.
  for (const bool tangential : {true, false}) {
    const double a = deg_to_rad(0.5);
    const RunLog log = free_swing(tangential ? a : 0.0, tangential ? 0.0 : a, 30 * small_period_s);
    const double period_s = measured_period_s(log, tangential);
    std::printf("small-amplitude period (%s): %.9f s, 2 pi sqrt(L/g) = %.9f s, rel %.2e\n",
                tangential ? "tangential" : "radial", period_s, small_period_s,
                period_s / small_period_s - 1.0);
    EXPECT_NEAR(period_s / small_period_s, 1.0, 1e-3);
    // Against the exact value the only errors left are numerical: ask for 1e-6.
    EXPECT_NEAR(period_s / exact_pendulum_period_s(kCable_m, g.gravity_mps2, a), 1.0, 1e-6);
  }
}

// Planar swings at large amplitude against 4 sqrt(L/g) K(sin(theta0/2)). The tangential angle is
// limited to below 90 deg by its definition (asin), so 120 deg is swung radially.
TEST(FreePendulum, LargeAmplitudePeriodMatchesEllipticIntegral) {
  struct Case {
    double amplitude_deg;
    bool tangential;
  };
  const CraneGeometry g{};
  for (const Case c : {Case{60.0, true}, Case{60.0, false}, Case{120.0, false}}) {
    const double a = deg_to_rad(c.amplitude_deg);
    const double exact_s = exact_pendulum_period_s(kCable_m, g.gravity_mps2, a);
    const RunLog log = free_swing(c.tangential ? a : 0.0, c.tangential ? 0.0 : a, 20 * exact_s);
    const double period_s = measured_period_s(log, c.tangential);
    std::printf("%5.1f deg %s: period %.9f s, exact %.9f s, rel %.2e\n", c.amplitude_deg,
                c.tangential ? "tangential" : "radial", period_s, exact_s,
                period_s / exact_s - 1.0);
    EXPECT_NEAR(period_s / exact_s, 1.0, 1e-6) << c.amplitude_deg << " deg";
  }
}

// Central five-point derivative of a sampled signal at sample k (step dt).
double five_point_rate(const std::vector<Sample>& s, std::size_t k, double dt,
                       double (*signal)(const Sample&)) {
  return (-signal(s[k + 2]) + 8.0 * signal(s[k + 1]) - 8.0 * signal(s[k - 1]) +
          signal(s[k - 2])) /
         (12.0 * dt);
}
double tangential_of(const Sample& s) { return s.swing_tangential_rad; }
double radial_of(const Sample& s) { return s.swing_radial_rad; }

// Energy drift over 20 s, relative to the swing energy E - E_rest (stricter than relative to E).
// Sampled at 400 Hz so that the integration step is exactly the default one (the default
// 0.0025 s step divides the sample interval) and the five-point rate estimate is accurate to
// 1e-10; the rates are not part of a Sample.
TEST(FreePendulum, EnergyDriftOverTwentySecondsIsBelowOnePpm) {
  const CraneGeometry g{};
  struct Case {
    double tangential_deg, radial_deg;
  };
  for (const Case c : {Case{0.5, 0.0}, Case{30.0, 20.0}, Case{0.0, 120.0}}) {
    const double sample_hz = 1.0 / SimulationOptions{}.max_step_s;
    const RunLog log =
        free_swing(deg_to_rad(c.tangential_deg), deg_to_rad(c.radial_deg), 20.0, sample_hz);
    const std::vector<Sample>& s = log.samples;
    const double dt = 1.0 / sample_hz;
    auto energy = [&](std::size_t k) {
      const SwingState state{s[k].swing_tangential_rad, s[k].swing_radial_rad,
                             five_point_rate(s, k, dt, tangential_of),
                             five_point_rate(s, k, dt, radial_of)};
      return pendulum_energy_per_kg(g, kCable_m, state);
    };
    const double rest_energy = -g.gravity_mps2 * kCable_m;
    const double e0 = energy(2);
    double drift = 0.0;
    for (std::size_t k = 2; k + 2 < s.size(); ++k) {
      drift = std::max(drift, std::abs(energy(k) - e0) / (e0 - rest_energy));
    }
    std::printf("release (%.1f, %.1f) deg: max relative swing-energy drift %.2e\n",
                c.tangential_deg, c.radial_deg, drift);
    EXPECT_LT(drift, 1e-6);
  }
}

// Released at rest from (tangential, radial), a spherical pendulum swings in the vertical plane
// through its start, with the planar period of the total deflection acos(cos t cos r).
TEST(FreePendulum, TiltedReleaseStaysPlanarWithPlanarPeriod) {
  const CraneGeometry g{};
  const double t0 = deg_to_rad(30.0), r0 = deg_to_rad(40.0);
  const double theta0 = std::acos(std::cos(t0) * std::cos(r0));
  const double exact_s = exact_pendulum_period_s(kCable_m, g.gravity_mps2, theta0);
  // A 50° swing at a 2.5 ms step: the bound below is that step's integrator error.
  const RunLog log = free_swing(t0, r0, 20 * exact_s, SimulationOptions{}.sample_hz, 0.0025);
  // Horizontal cable direction (u.e_r, u.e_t) = (sin r cos t, sin t) keeps its azimuth.
  const double az = std::atan2(std::sin(t0), std::sin(r0) * std::cos(t0));
  double off_plane = 0.0;
  for (const Sample& s : log.samples) {
    const double ur = std::sin(s.swing_radial_rad) * std::cos(s.swing_tangential_rad);
    const double ut = std::sin(s.swing_tangential_rad);
    off_plane = std::max(off_plane, std::abs(ur * std::sin(az) - ut * std::cos(az)));
  }
  const double period_s = measured_period_s(log, true);
  std::printf("tilted release: off-plane %.2e, period rel error %.2e\n", off_plane,
              period_s / exact_s - 1.0);
  // The off-plane drift is the integrator's: 1.2e-8 at 2.5 ms, falling 16-fold per halving of
  // the step (fourth order; 3.1e-6 at the default 10 ms, as fourth order predicts).
  EXPECT_LT(off_plane, 1e-7);
  EXPECT_NEAR(period_s / exact_s, 1.0, 1e-6);
}

// Conical pendulum: the cable at cone angle phi circling at Omega^2 = g / (L cos phi). Its
// coordinates are known in closed form, so the accelerations the core computes must equal their
// second time derivatives (five-point finite differences of the closed form).
TEST(FreePendulum, ConicalMotionSatisfiesTheEquationsOfMotion) {
  const CraneGeometry g{};
  const double phi = deg_to_rad(35.0);
  const double omega = std::sqrt(g.gravity_mps2 / (kCable_m * std::cos(phi)));
  auto coords = [&](double t) {
    const double ur = std::sin(phi) * std::cos(omega * t), ut = std::sin(phi) * std::sin(omega * t);
    return std::array<double, 2>{std::asin(ut), std::atan2(ur, std::cos(phi))};
  };
  const double h = 1e-3;
  JointKinematics q;
  q.luff_rad = deg_to_rad(50.0);
  q.cable_m = kCable_m;
  for (double t = 0.05; t < 2.0; t += 0.1) {
    std::array<double, 2> x[5];
    for (int i = 0; i < 5; ++i) x[i] = coords(t + (i - 2) * h);
    double rate[2], acc[2];
    for (int c = 0; c < 2; ++c) {
      rate[c] = (-x[4][c] + 8.0 * x[3][c] - 8.0 * x[1][c] + x[0][c]) / (12.0 * h);
      acc[c] = (-x[4][c] + 16.0 * x[3][c] - 30.0 * x[2][c] + 16.0 * x[1][c] - x[0][c]) /
               (12.0 * h * h);
    }
    const SwingAcceleration a =
        swing_acceleration(g, Effects{}, q, SwingState{x[2][0], x[2][1], rate[0], rate[1]});
    // Finite-difference error ~ (Omega h)^4 Omega^2 / 90 ~ 1e-12 and round-off ~ 3 eps / h^2 ~
    // 1e-9 rad/s^2; the accelerations themselves are of order 10 rad/s^2.
    EXPECT_NEAR(a.tangential, acc[0], 1e-7) << "t = " << t;
    EXPECT_NEAR(a.radial, acc[1], 1e-7) << "t = " << t;
  }
}

// Slow hoisting conserves the pendulum's adiabatic invariant E / omega ~ L^(3/2) theta0^2, so a
// small swing grows as L^(-3/4) while the cable is hauled in (the 2 L' theta' term feeds it) and
// shrinks while it is paid out. Hauling 1.0 m -> 0.5 m in 40 s keeps L' / (L omega) below 0.006.
TEST(FreePendulum, SlowHoistingScalesTheAmplitudeAsLToTheMinusThreeQuarters) {
  struct Case {
    double from_m, to_m;
  };
  for (const Case c : {Case{1.0, 0.5}, Case{0.5, 1.0}}) {
    CraneModel model = paper_ideal_model();
    model.effects.initial_swing_tangential_rad = deg_to_rad(1.0);
    JointCommands commands;
    commands.of(Axis::hoist) = BangCoastBang{2.0, 2.0, 40.0, c.to_m - c.from_m}.to_rate_profile();
    SimulationOptions options;
    options.duration_s = 50.0;
    const RunLog log =
        simulate_run(model, commands, {0.0, deg_to_rad(50.0), c.from_m}, options);
    double amplitude = 0.0;
    for (const Sample& s : log.samples) {
      if (s.t_s > 42.0) amplitude = std::max(amplitude, std::abs(s.swing_tangential_rad));
    }
    const double expected = deg_to_rad(1.0) * std::pow(c.to_m / c.from_m, -0.75);
    std::printf("hoisting %.1f -> %.1f m: amplitude %.5f deg, adiabatic %.5f deg\n", c.from_m,
                c.to_m, rad_to_deg(amplitude), rad_to_deg(expected));
    // The largest sample misses the peak by up to (omega dt)^2 / 8 = 2.5e-4 at 0.5 m.
    EXPECT_NEAR(amplitude / expected, 1.0, 1e-3);
  }
}

}  // namespace
}  // namespace swingfree
