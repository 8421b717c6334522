// The independent engine against closed forms for the mechanisms only it has (the hook's second
// pendulum, the elastic boom tip), and its logger.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

#include "independent_crane/fly.hpp"
#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/units.hpp"

namespace independent_crane {
namespace {

using swingfree::Axis;
using swingfree::BangCoastBang;
using swingfree::deg_to_rad;
using swingfree::JointCommands;
using swingfree::MeasuredRun;
using swingfree::StartConfiguration;

// Frequencies (Hz) of a signal's two strongest lines between 0.1 and 6 Hz, lower first: the
// largest maximum of its Hann-windowed spectrum, and the largest local maximum at least 0.3 Hz
// from it (closer ones are the first line's own side lobes).
std::array<double, 2> two_spectral_peaks(const std::vector<double>& y, double sample_hz) {
  const double pi = 3.141592653589793;
  const std::size_t n = y.size();
  std::vector<double> f, power;
  for (double hz = 0.1; hz <= 6.0; hz += 0.002) {
    std::complex<double> sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double hann = 0.5 - 0.5 * std::cos(2.0 * pi * k / (n - 1));
      sum += hann * y[k] * std::polar(1.0, -2.0 * pi * hz * k / sample_hz);
    }
    f.push_back(hz);
    power.push_back(std::norm(sum));
  }
  const std::size_t first = std::max_element(power.begin(), power.end()) - power.begin();
  std::size_t second = first;
  for (std::size_t i = 1; i + 1 < power.size(); ++i) {
    const bool local_max = power[i] >= power[i - 1] && power[i] >= power[i + 1];
    if (local_max && std::abs(f[i] - f[first]) > 0.3 && (second == first || power[i] > power[second])) {
      second = i;
    }
  }
  return {std::min(f[first], f[second]), std::max(f[first], f[second])};
}

// Natural frequencies (Hz) of x'' = -A x for a 2 x 2 A.
std::array<double, 2> mode_frequencies(const Eigen::Matrix2d& a) {
  const Eigen::Vector2cd w2 = a.eigenvalues();
  const double pi = 3.141592653589793;
  std::array<double, 2> out{std::sqrt(w2[0].real()) / (2 * pi), std::sqrt(w2[1].real()) / (2 * pi)};
  if (out[0] > out[1]) std::swap(out[0], out[1]);
  return out;
}

// A 3 deg slew with short ramps (that shake the boom tip) on ideal actuators, then 30 s of free swing with the boom still: the tangential
// swing after the move. About 1.5 deg of swing, where the linearized modes hold (after a 30 deg
// slew the swing reaches 15 deg and the upper modes sit 0.7 to 1 % off them).
std::vector<double> free_swing_after_a_slew(const Crane& crane, double cable_m) {
  JointCommands c;
  c.of(Axis::slew) = BangCoastBang{0.13, 0.13, 2.0, deg_to_rad(3.0)}.to_rate_profile();
  const MeasuredRun run = fly(crane, c, StartConfiguration{0.0, deg_to_rad(45.0), cable_m}, 32.0,
                              SensorModel::exact());
  return std::vector<double>(run.swing_tangential_rad.begin() + 200, run.swing_tangential_rad.end());
}

TEST(IndependentCrane, HookAndPayloadSwingInTheDoublePendulumsNormalModes) {
  Crane crane{swingfree::paper_ideal_model()};
  crane.hook = HookPendulum{0.4, 2.0};
  const double l1 = 1.0, l2 = 0.4, m1 = 1.0, m2 = 2.0, g = 9.81;
  // Linearized about hanging straight down, in the two angles: M q'' + K q = 0 with
  // M = [(m1+m2) l1^2, m2 l1 l2; m2 l1 l2, m2 l2^2], K = diag((m1+m2) g l1, m2 g l2).
  Eigen::Matrix2d mass, stiffness;
  mass << (m1 + m2) * l1 * l1, m2 * l1 * l2, m2 * l1 * l2, m2 * l2 * l2;
  stiffness << (m1 + m2) * g * l1, 0.0, 0.0, m2 * g * l2;
  const auto expected = mode_frequencies(mass.inverse() * stiffness);
  const auto peaks = two_spectral_peaks(free_swing_after_a_slew(crane, l1), 100.0);
  std::printf("double pendulum: modes %.3f / %.3f Hz, spectral peaks %.3f / %.3f Hz\n",
              expected[0], expected[1], peaks[0], peaks[1]);
  // The Hann window's main lobe over 30 s is +-0.067 Hz; its peak sits within a few grid steps.
  EXPECT_NEAR(peaks[0], expected[0], 0.01);
  EXPECT_NEAR(peaks[1], expected[1], 0.01);
}

TEST(IndependentCrane, ElasticBoomTipAndPendulumSwingInTheirCoupledModes) {
  Crane crane{swingfree::paper_ideal_model()};
  crane.boom_tip = FlexibleBoomTip{2.0, 0.005, 0.5};
  const double l = 1.0, g = 9.81, w = 2.0 * 3.141592653589793 * 2.0, mu = 0.5;
  // Horizontal, in (tip deflection x_t, payload x_p): the tip on its spring pulled by the cable's
  // horizontal tension mu g (x_p - x_t) / l (per tip mass), the payload a pendulum from the tip.
  Eigen::Matrix2d a;
  a << w * w + mu * g / l, -mu * g / l, -g / l, g / l;
  const auto expected = mode_frequencies(a);
  const auto peaks = two_spectral_peaks(free_swing_after_a_slew(crane, l), 100.0);
  std::printf("elastic tip: modes %.3f / %.3f Hz, spectral peaks %.3f / %.3f Hz\n", expected[0],
              expected[1], peaks[0], peaks[1]);
  EXPECT_NEAR(peaks[0], expected[0], 0.01);
  EXPECT_NEAR(peaks[1], expected[1], 0.01);
}

// The boom's acceleration drives the tip's mass as well as the load: in the boom's frame the
// tip on its spring feels -a like the pendulum does. Linearized, horizontal, per unit mass, with
// x_t the deflection and x_p the payload relative to the rigid tip:
//   x_t'' = -w^2 x_t - 2 zeta w x_t' + mu g (x_p - x_t) / l - a,   x_p'' = -g (x_p - x_t) / l - a.
// A small slew with short ramps on ideal actuators, against this model driven by the rigid tip's
// tangential acceleration rho * slew'' (the centripetal part is second order in a 3 deg move).
TEST(IndependentCrane, TheBoomsAccelerationDrivesItsElasticTip) {
  Crane crane{swingfree::paper_ideal_model()};
  crane.boom_tip = FlexibleBoomTip{2.0, 0.03, 0.5};
  const double l = 1.0, g = 9.81, w = 2.0 * 3.141592653589793 * 2.0, mu = 0.5, zeta = 0.03;
  const double luff = deg_to_rad(45.0);
  const swingfree::CraneGeometry& geo = crane.model.geometry;
  const double rho = geo.pivot_offset_m + geo.boom_length_m * std::cos(luff);
  JointCommands c;
  const BangCoastBang move{0.13, 0.13, 2.0, deg_to_rad(3.0)};
  c.of(Axis::slew) = move.to_rate_profile();
  const double hz = 1000.0, duration = 6.0;
  const MeasuredRun run =
      fly(crane, c, StartConfiguration{0.0, luff, l}, duration, SensorModel::exact(hz));
  // The slew's acceleration: the rate profile's slope (piecewise constant), from its samples.
  const auto& profile = c.of(Axis::slew);
  const double h = 1.0 / hz;
  double xt = 0.0, vt = 0.0, xp = 0.0, vp = 0.0, err_sq = 0.0, ref_sq = 0.0;
  for (std::size_t k = 0; k + 1 < run.size(); ++k) {
    const double t = k * h;
    const double a = rho * (profile.rate_at(t + h) - profile.rate_at(t)) / h;
    // Semi-implicit Euler at 1 ms: the 2.3 Hz mode's phase error is 1e-4 per period.
    const double at = -w * w * xt - 2.0 * zeta * w * vt + mu * g * (xp - xt) / l - a;
    const double ap = -g * (xp - xt) / l - a;
    vt += h * at;
    vp += h * ap;
    xt += h * vt;
    xp += h * vp;
    const double theta = (xp - xt) / l;
    err_sq += std::pow(run.swing_tangential_rad[k + 1] - theta, 2);
    ref_sq += theta * theta;
  }
  const double rel = std::sqrt(err_sq / ref_sq);
  std::printf("elastic tip driven by the boom: the engine %.2f %% off the linear model\n",
              100 * rel);
  EXPECT_LT(rel, 0.05);
}

TEST(IndependentCrane, LoggerQuantizesSkewsAndAddsTheNoiseItIsGiven) {
  JointCommands c;
  c.of(Axis::slew) = BangCoastBang{0.8, 0.8, 3.0, deg_to_rad(30.0)}.to_rate_profile();
  c.of(Axis::luff) = BangCoastBang{0.8, 0.8, 3.0, deg_to_rad(10.0)}.to_rate_profile();
  const Crane crane{swingfree::paper_servo_model()};
  const StartConfiguration start{0.0, deg_to_rad(45.0), 1.0};
  const MeasuredRun exact = fly(crane, c, start, 10.0, SensorModel::exact());
  SensorModel skewed = SensorModel::exact();
  skewed.skew_s[1] = 0.01;  // the luff read one row late
  skewed.swing_noise_deg = 0.02;
  skewed.joint_quantum_deg = 0.01;
  const MeasuredRun logged = fly(crane, c, start, 10.0, skewed);
  const double quantum = deg_to_rad(0.01);
  double noise_sq = 0.0;
  for (std::size_t k = 0; k + 1 < logged.size(); ++k) {
    EXPECT_NEAR(logged.joint[0][k] / quantum, std::round(logged.joint[0][k] / quantum), 1e-6);
    EXPECT_NEAR(logged.joint[1][k], exact.joint[1][k + 1], 0.5 * quantum + 1e-12);
    noise_sq += std::pow(logged.swing_tangential_rad[k] - exact.swing_tangential_rad[k], 2);
  }
  // 1000 samples: the standard deviation's own scatter is 2.2 %.
  EXPECT_NEAR(swingfree::rad_to_deg(std::sqrt(noise_sq / (logged.size() - 1))), 0.02, 0.002);
}

}  // namespace
}  // namespace independent_crane
