// Slow, small maneuvers: the nonlinear core against the linear models of docs/linear-model.md,
// (a) linear in the swing with the joint motion kept exactly (integrated here by fine RK4) and
// (b) its slow-maneuver limit, two forced oscillators with frozen coefficients (closed form).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "sim_test_support.hpp"

namespace swingfree {
namespace {

using test::bcb_motion;
using test::Motion1d;

struct Maneuver {
  BangCoastBang slew, luff, hoist;
  StartConfiguration start;
};

// Swing state (theta1, theta2, theta1', theta2'): tangential and radial, docs/linear-model.md.
using LinearState = std::array<double, 4>;

// Right-hand side of the model linear in the swing angles and rates (docs/linear-model.md, eqs
// L1-L2), with the boom tip's motion evaluated exactly from the joint trajectories (on the pieces
// that hold at piece_t).
LinearState linear_rhs(const CraneModel& model, const Maneuver& m, double t, double piece_t,
                       const LinearState& x) {
  const CraneGeometry& g = model.geometry;
  const Effects& e = model.effects;
  const Motion1d a = bcb_motion(m.slew, m.start.slew_rad, t, piece_t);
  const Motion1d b = bcb_motion(m.luff, m.start.luff_rad, t, piece_t);
  const Motion1d l = bcb_motion(m.hoist, m.start.cable_m, t, piece_t);
  const double lb = g.boom_length_m, cb = std::cos(b.position), sb = std::sin(b.position);
  const double rho = g.pivot_offset_m + lb * cb;
  const double rho_dot = -lb * sb * b.rate;
  const double rho_ddot = -lb * (cb * b.rate * b.rate + sb * b.acc);
  const double z_ddot = lb * (cb * b.acc - sb * b.rate * b.rate);
  const double tip_r = rho_ddot - a.rate * a.rate * rho;     // radial tip acceleration
  const double tip_t = 2.0 * a.rate * rho_dot + a.acc * rho;  // tangential tip acceleration
  const double cs = std::cos(a.position), ss = std::sin(a.position);
  const double wind_r = cs * e.wind_x_mps2 + ss * e.wind_y_mps2;
  const double wind_t = -ss * e.wind_x_mps2 + cs * e.wind_y_mps2;
  const double drag = 2.0 * l.rate + e.swing_damping_per_s * l.position;  // 2L' + cL
  const double stiff = g.gravity_mps2 + z_ddot;
  const double th1 = x[0], th2 = x[1], d1 = x[2], d2 = x[3], L = l.position;
  const double acc1 = (wind_t - tip_t - drag * (d1 + a.rate * th2) -
                       L * (2.0 * a.rate * d2 + a.acc * th2 - a.rate * a.rate * th1) - stiff * th1) /
                      L;
  const double acc2 = (wind_r - tip_r - drag * (d2 - a.rate * th1) +
                       L * (2.0 * a.rate * d1 + a.acc * th1 + a.rate * a.rate * th2) - stiff * th2) /
                      L;
  return {d1, d2, acc1, acc2};
}

// The linear model from its rest state (wind / g) by RK4 with n steps per sample interval.
std::vector<LinearState> integrate_linear(const CraneModel& model, const Maneuver& m,
                                          const std::vector<Sample>& samples, int n) {
  const double g = model.geometry.gravity_mps2;
  const double cs = std::cos(m.start.slew_rad), ss = std::sin(m.start.slew_rad);
  LinearState x{(-ss * model.effects.wind_x_mps2 + cs * model.effects.wind_y_mps2) / g,
                (cs * model.effects.wind_x_mps2 + ss * model.effects.wind_y_mps2) / g, 0.0, 0.0};
  std::vector<LinearState> out{x};
  auto axpy = [](const LinearState& x0, double h, const LinearState& k) {
    LinearState y;
    for (int i = 0; i < 4; ++i) y[i] = x0[i] + h * k[i];
    return y;
  };
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const double t0 = samples[k - 1].t_s, h = (samples[k].t_s - t0) / n;
    for (int i = 0; i < n; ++i) {
      // Sample times are on the knots' grid: no step straddles a knot.
      const double t = t0 + i * h, mid = t + 0.5 * h;
      const LinearState k1 = linear_rhs(model, m, t, mid, x);
      const LinearState k2 = linear_rhs(model, m, mid, mid, axpy(x, 0.5 * h, k1));
      const LinearState k3 = linear_rhs(model, m, mid, mid, axpy(x, 0.5 * h, k2));
      const LinearState k4 = linear_rhs(model, m, t + h, mid, axpy(x, h, k3));
      for (int j = 0; j < 4; ++j) x[j] += h / 6.0 * (k1[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
    }
    out.push_back(x);
  }
  return out;
}

// The slow-maneuver limit (eqs L3-L4) in closed form: theta'' + w^2 theta = f(t) with f
// piecewise constant (bang-coast-bang accelerations) is a sum of step responses
// df_k (1 - cos w (t - t_k)) / w^2.
double step_sum_response(const BangCoastBang& b, double gain, double omega, double t) {
  const double v = b.peak_rate();
  // (time, jump of the joint acceleration)
  const double steps[4][2] = {{0.0, v / b.tp1_s},
                              {b.tp1_s, -v / b.tp1_s},
                              {b.tf_s - b.tp2_s, -v / b.tp2_s},
                              {b.tf_s, v / b.tp2_s}};
  double theta = 0.0;
  for (const auto& s : steps) {
    if (t > s[0]) theta += gain * s[1] * (1.0 - std::cos(omega * (t - s[0]))) / (omega * omega);
  }
  return theta;
}

RunLog run_core(const CraneModel& model, const Maneuver& m) {
  const JointCommands c = test::bcb_commands(m.slew, m.luff, m.hoist);
  SimulationOptions options;
  options.duration_s = default_duration_s(model, c, m.start);
  RunLog log = simulate_run(model, c, m.start, options);
  EXPECT_EQ(log.status, SimulationStatus::completed);
  return log;
}

// Peak swing excursion from the rest direction, and the largest difference from a model.
struct Comparison {
  double peak_rad{0.0}, max_difference_rad{0.0};
};
Comparison compare(const std::vector<Sample>& core, const std::vector<std::array<double, 2>>& model) {
  Comparison c;
  for (std::size_t k = 0; k < core.size(); ++k) {
    const double t1 = core[k].swing_tangential_rad, t2 = core[k].swing_radial_rad;
    c.peak_rad = std::max({c.peak_rad, std::abs(t1 - core[0].swing_tangential_rad),
                           std::abs(t2 - core[0].swing_radial_rad)});
    c.max_difference_rad =
        std::max({c.max_difference_rad, std::abs(t1 - model[k][0]), std::abs(t2 - model[k][1])});
  }
  return c;
}

// Slew 2 deg and luff 1 deg (times `scale`) in 6 s from luff 50 deg.
Maneuver slow_small_maneuver(double scale = 1.0) {
  return Maneuver{BangCoastBang{2.0, 2.0, 6.0, deg_to_rad(2.0 * scale)},
                  BangCoastBang{1.5, 2.5, 6.0, deg_to_rad(1.0 * scale)}, BangCoastBang{},
                  StartConfiguration{0.0, deg_to_rad(50.0), 1.0}};
}

std::vector<std::array<double, 2>> angles_of(const std::vector<LinearState>& x) {
  std::vector<std::array<double, 2>> out;
  for (const LinearState& s : x) out.push_back({s[0], s[1]});
  return out;
}

// The model linear in the swing drops only terms of second order in the swing (the swing here is
// ~1e-3 rad, the wind's offset 6e-3 rad): it must agree to 0.1 % of the peak, with and without
// hoisting, wind, damping and a pivot offset.
TEST(LinearModel, LinearInSwingMatchesNonlinearCoreOnSlowSmallManeuver) {
  CraneModel with_effects = paper_ideal_model();
  with_effects.geometry.pivot_offset_m = 0.3;
  with_effects.effects.wind_x_mps2 = 0.05;
  with_effects.effects.wind_y_mps2 = 0.03;
  with_effects.effects.swing_damping_per_s = 0.1;
  Maneuver hoisting = slow_small_maneuver();
  hoisting.hoist = BangCoastBang{2.0, 2.0, 6.0, -0.05};
  const std::pair<CraneModel, Maneuver> cases[] = {{paper_ideal_model(), slow_small_maneuver()},
                                                   {with_effects, hoisting}};
  for (const auto& [model, m] : cases) {
    const RunLog log = run_core(model, m);
    const Comparison c = compare(log.samples, angles_of(integrate_linear(model, m, log.samples, 10)));
    std::printf("linear-in-swing model: peak %.4f deg, max difference %.3e deg (%.2e of peak)\n",
                rad_to_deg(c.peak_rad), rad_to_deg(c.max_difference_rad),
                c.max_difference_rad / c.peak_rad);
    EXPECT_GT(rad_to_deg(c.peak_rad), 0.02);
    EXPECT_LT(c.max_difference_rad, 1e-3 * c.peak_rad);
  }
}

// The slow-maneuver limit with coefficients frozen at the start: a few percent of the peak. What
// it leaves out (the change of rho and Lb sin(luff) during the move, tan(50 deg) * 1 deg = 2 %;
// centripetal and Coriolis tip accelerations) is one order higher in the joint motion, so the
// relative error falls in proportion to the maneuver's size: a quarter of it at a quarter size.
TEST(LinearModel, ForcedOscillatorLimitMatchesWithinAFewPercent) {
  const CraneModel model = paper_ideal_model();
  const CraneGeometry& g = model.geometry;
  double relative[2];
  for (const double scale : {1.0, 0.25}) {
    const Maneuver m = slow_small_maneuver(scale);
    const RunLog log = run_core(model, m);
    const double L = m.start.cable_m, omega = std::sqrt(g.gravity_mps2 / L);
    const double rho = g.pivot_offset_m + g.boom_length_m * std::cos(m.start.luff_rad);
    const double lift = g.boom_length_m * std::sin(m.start.luff_rad);
    std::vector<std::array<double, 2>> closed_form;
    for (const Sample& s : log.samples) {
      closed_form.push_back({step_sum_response(m.slew, -rho / L, omega, s.t_s),
                             step_sum_response(m.luff, lift / L, omega, s.t_s)});
    }
    const Comparison c = compare(log.samples, closed_form);
    relative[scale == 1.0 ? 0 : 1] = c.max_difference_rad / c.peak_rad;
    std::printf("forced-oscillator limit x%.2f: peak %.4f deg, max difference %.3e deg (%.3f %%)\n",
                scale, rad_to_deg(c.peak_rad), rad_to_deg(c.max_difference_rad),
                100.0 * c.max_difference_rad / c.peak_rad);
  }
  EXPECT_LT(relative[0], 0.05);
  EXPECT_NEAR(relative[0] / relative[1], 4.0, 0.5);
}

}  // namespace
}  // namespace swingfree
