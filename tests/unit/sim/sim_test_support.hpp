// Helpers shared by the simulation tests: analytic joint motion of bang-coast-bang profiles,
// the seed paper's test maneuver, zero-crossing periods, the complete elliptic integral, and a
// sample collector with a bitwise comparison of samples.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::test {

// Position, rate and acceleration of one axis at one instant.
struct Motion1d {
  double position, rate, acc;
};

// Closed-form motion of an ideal actuator following a bang-coast-bang rate profile from `start`,
// written out piece by piece so that it does not rely on RateProfile's integration. The piece is
// the one that holds at piece_t_s: an integrator passes its step's midpoint, so that a stage at
// a knot sees the acceleration of the step's own piece (as the core's simulator does).
inline Motion1d bcb_motion(const BangCoastBang& b, double start, double t_s, double piece_t_s) {
  const double v = b.peak_rate();
  const double t_decel = b.tf_s - b.tp2_s;
  const double p1 = start + 0.5 * v * b.tp1_s;
  const double p2 = p1 + v * (t_decel - b.tp1_s);
  if (piece_t_s < 0.0) return {start, 0.0, 0.0};
  if (piece_t_s < b.tp1_s) {
    const double a1 = v / b.tp1_s;
    return {start + 0.5 * a1 * t_s * t_s, a1 * t_s, a1};
  }
  if (piece_t_s < t_decel) return {p1 + v * (t_s - b.tp1_s), v, 0.0};
  if (piece_t_s < b.tf_s) {
    const double a2 = v / b.tp2_s, dt = t_s - t_decel;
    return {p2 + v * dt - 0.5 * a2 * dt * dt, v - a2 * dt, -a2};
  }
  return {start + b.distance, 0.0, 0.0};
}
inline Motion1d bcb_motion(const BangCoastBang& b, double start, double t_s) {
  return bcb_motion(b, start, t_s, t_s);
}

// Joint commands made of one bang-coast-bang profile per axis (a zero distance means no motion).
inline JointCommands bcb_commands(const BangCoastBang& slew, const BangCoastBang& luff,
                                  const BangCoastBang& hoist) {
  JointCommands c;
  const BangCoastBang* axes[kAxisCount] = {&slew, &luff, &hoist};
  for (int a = 0; a < kAxisCount; ++a) {
    if (axes[a]->distance != 0.0) c.axis[a] = axes[a]->to_rate_profile();
  }
  return c;
}

// The seed paper's test maneuver (luff 65 -> 35 deg, slew 0 -> 40 deg) with its Table 6
// parameters "optimized with actuator dynamics".
inline JointCommands paper_table6_servo_commands() {
  return bcb_commands(BangCoastBang{1.73, 2.58, 4.66, deg_to_rad(40.0)},
                      BangCoastBang{1.59, 1.28, 3.47, deg_to_rad(-30.0)}, BangCoastBang{});
}
inline StartConfiguration paper_start() { return {0.0, deg_to_rad(65.0), 1.0}; }

// Times where a sampled signal crosses zero upwards, linearly interpolated between samples.
inline std::vector<double> upward_zero_crossings_s(
    const std::vector<Sample>& samples, const std::function<double(const Sample&)>& signal) {
  std::vector<double> times;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double y0 = signal(samples[k - 1]), y1 = signal(samples[k]);
    if (y0 < 0.0 && y1 >= 0.0) {
      const double t0 = samples[k - 1].t_s, t1 = samples[k].t_s;
      times.push_back(t0 + (t1 - t0) * (-y0) / (y1 - y0));
    }
  }
  return times;
}

// Complete elliptic integral of the first kind K(k) (modulus k) by the arithmetic-geometric mean:
// K(k) = pi / (2 AGM(1, sqrt(1 - k^2))).
inline double complete_elliptic_k(double k) {
  double a = 1.0, g = std::sqrt(1.0 - k * k);
  while (std::abs(a - g) > 1e-15 * a) {
    const double next_a = 0.5 * (a + g);
    g = std::sqrt(a * g);
    a = next_a;
  }
  return kPi / (2.0 * a);
}

// Exact period of a planar pendulum released from rest at amplitude theta0: 4 sqrt(L/g) K(sin(theta0/2)).
inline double exact_pendulum_period_s(double cable_m, double gravity_mps2, double theta0_rad) {
  return 4.0 * std::sqrt(cable_m / gravity_mps2) * complete_elliptic_k(std::sin(0.5 * theta0_rad));
}

// Largest absolute difference of two sampled signals over the common samples.
inline double max_abs_difference(const std::vector<Sample>& a, const std::vector<Sample>& b,
                                 const std::function<double(const Sample&)>& signal) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    worst = std::max(worst, std::abs(signal(a[k]) - signal(b[k])));
  }
  return worst;
}

// Keeps every sample a run delivers.
class CollectSamples final : public SampleSink {
 public:
  bool on_sample(const Sample& s) override {
    samples.push_back(s);
    return true;
  }
  std::vector<Sample> samples;
};

// Two runs that must agree to the bit: commands, joints and swing of one sample each.
inline void expect_same_bits(const Sample& a, const Sample& b) {
  EXPECT_EQ(a.t_s, b.t_s);
  for (int i = 0; i < kAxisCount; ++i) {
    EXPECT_EQ(a.cmd_rate[i], b.cmd_rate[i]) << "axis " << i << " t " << a.t_s;
    EXPECT_EQ(a.joint[i], b.joint[i]) << "axis " << i << " t " << a.t_s;
    EXPECT_EQ(a.joint_rate[i], b.joint_rate[i]) << "axis " << i << " t " << a.t_s;
  }
  EXPECT_EQ(a.swing_tangential_rad, b.swing_tangential_rad) << "t " << a.t_s;
  EXPECT_EQ(a.swing_radial_rad, b.swing_radial_rad) << "t " << a.t_s;
}

}  // namespace swingfree::test
