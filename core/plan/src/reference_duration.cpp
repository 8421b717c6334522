#include "swingfree/plan/reference_duration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "swingfree/sim/payload.hpp"
#include "two_row_lp.hpp"

namespace swingfree {

double CableRamp::length_at_m(double t_s) const {
  if (start_m == end_m || speed_m_s <= 0.0) return start_m;
  const double moved = speed_m_s * t_s;
  return end_m > start_m ? std::min(end_m, start_m + moved) : std::max(end_m, start_m - moved);
}

namespace {

constexpr double kTravelTolerance = 1e-6;

using Mat2 = std::array<double, 4>;  // row-major 2x2
using Vec2 = std::array<double, 2>;

Mat2 multiply(const Mat2& p, const Mat2& q) {
  return {p[0] * q[0] + p[1] * q[2], p[0] * q[1] + p[1] * q[3],
          p[2] * q[0] + p[3] * q[2], p[2] * q[1] + p[3] * q[3]};
}

// The linear pendulum on a moving cable, L theta'' + 2 L' theta' + g theta = -a (a: the
// suspension point's acceleration along the swing), as theta' = f(t, theta) for the state
// (theta, theta').
Vec2 pendulum_rate(const CableRamp& cable, double gravity, double t, const Vec2& s) {
  const double length = cable.length_at_m(t);
  const bool ramping = cable.start_m != cable.end_m && length != cable.end_m;
  const double length_rate =
      ramping ? (cable.end_m > cable.start_m ? cable.speed_m_s : -cable.speed_m_s) : 0.0;
  return {s[1], -(2.0 * length_rate * s[1] + gravity * s[0]) / length};
}

// State transition matrices Phi(t_k, 0) of the unforced pendulum at the knots t_k = k h,
// k = 0..n, by classical Runge-Kutta with steps of at most a 400th of the shortest period.
std::vector<Mat2> transitions(const CableRamp& cable, double gravity, double h, int n) {
  const double shortest = std::min(cable.start_m, cable.end_m);
  const double period = 2.0 * kPi * std::sqrt(shortest / gravity);
  const int sub = std::max(1, static_cast<int>(std::ceil(h / (period / 400.0))));
  const double dt = h / sub;
  std::vector<Mat2> out(static_cast<std::size_t>(n) + 1);
  out[0] = {1.0, 0.0, 0.0, 1.0};
  std::array<Vec2, 2> cols{Vec2{1.0, 0.0}, Vec2{0.0, 1.0}};
  double t = 0.0;
  for (int k = 1; k <= n; ++k) {
    for (int s = 0; s < sub; ++s, t += dt) {
      for (Vec2& y : cols) {
        const auto add = [](const Vec2& p, const Vec2& q, double f) {
          return Vec2{p[0] + f * q[0], p[1] + f * q[1]};
        };
        const Vec2 k1 = pendulum_rate(cable, gravity, t, y);
        const Vec2 k2 = pendulum_rate(cable, gravity, t + 0.5 * dt, add(y, k1, 0.5 * dt));
        const Vec2 k3 = pendulum_rate(cable, gravity, t + 0.5 * dt, add(y, k2, 0.5 * dt));
        const Vec2 k4 = pendulum_rate(cable, gravity, t + dt, add(y, k3, dt));
        for (int i = 0; i < 2; ++i) y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
      }
    }
    t = k * h;
    out[static_cast<std::size_t>(k)] = {cols[0][0], cols[1][0], cols[0][1], cols[1][1]};
  }
  return out;
}

// The program whose optimum is the travel-maximizing rate history of duration `duration_s` that
// leaves the pendulum at rest, in the form of solve_two_row_lp. A rate step du at t_k changes
// theta' by -du / L(t_k), so the final state is sum_k (u_k - u_(k-1)) b_k with
// b_k = Phi(tf, t_k) (0, -1/L(t_k)); per interval that is u_k (b_k - b_(k+1)). The theta' row
// is divided by the final angular frequency to weigh both rows alike.
struct TravelProgram {
  std::vector<double> c;
  std::vector<std::array<double, 2>> a;
};

TravelProgram travel_program(double duration_s, const CableRamp& cable, double gravity, int n) {
  const double h = duration_s / n;
  const std::vector<Mat2> phi = transitions(cable, gravity, h, n);
  const Mat2& total = phi.back();
  const double omega_end = std::sqrt(gravity / cable.length_at_m(duration_s));
  std::vector<Vec2> b(static_cast<std::size_t>(n) + 1);
  for (int k = 0; k <= n; ++k) {
    const Mat2& p = phi[static_cast<std::size_t>(k)];
    const double det = p[0] * p[3] - p[1] * p[2];
    const Mat2 inverse{p[3] / det, -p[1] / det, -p[2] / det, p[0] / det};
    const Mat2 from_k = multiply(total, inverse);
    const double kick = -1.0 / cable.length_at_m(k * h);
    b[static_cast<std::size_t>(k)] = {from_k[1] * kick, from_k[3] * kick / omega_end};
  }
  std::vector<double> c(static_cast<std::size_t>(n), h);
  std::vector<std::array<double, 2>> a(static_cast<std::size_t>(n));
  for (std::size_t k = 0; k < a.size(); ++k) {
    a[k] = {b[k][0] - b[k + 1][0], b[k][1] - b[k + 1][1]};
  }
  return {std::move(c), std::move(a)};
}

}  // namespace

SpeedLimitedOptimum speed_limited_optimum(double travel_s, const CableRamp& cable,
                                          double gravity_mps2, int intervals,
                                          double resolution_s) {
  SpeedLimitedOptimum out;
  if (!(travel_s > 0.0)) return out;
  const double longest_m = std::max(cable.start_m, cable.end_m);
  const double period = 2.0 * kPi * std::sqrt(longest_m / gravity_mps2);
  // Travel is reached within kTravelTolerance: the transitions come from Runge-Kutta steps, so a
  // full-speed move of whole periods is not exactly at rest (1e-9 of the travel) and without a
  // tolerance would need a few ms more.
  const double needed_s = travel_s * (1.0 - kTravelTolerance);
  // The shortest duration whose longest travel reaches the travel asked for, to within
  // `resolution_s`: a root bracket on the longest travel, which grows with the duration (a plan
  // padded with rest stays at rest).
  struct Trial {
    double duration_s;
    double travel_s;  // the longest travel in that duration
  };
  const auto solve = [&](double duration_s) {
    const TravelProgram p = travel_program(duration_s, cable, gravity_mps2, intervals);
    return Trial{duration_s, detail::two_row_lp_value(p.c, p.a)};
  };
  Trial lo = solve(travel_s), hi = lo;  // lo never reaches, hi always does
  if (lo.travel_s < needed_s) {
    // The travel time itself is enough when the full-speed move ends at rest (a whole number of
    // periods on a fixed cable); otherwise the answer lies above it, at most T/3 on a fixed cable.
    hi = solve(travel_s + 0.5 * period);
    while (hi.travel_s < needed_s) lo = hi, hi = solve(hi.duration_s + 0.5 * period);
    // Regula falsi, Illinois variant: an end kept twice in a row has its weight halved, so both
    // ends close in on the answer.
    double lo_gap = lo.travel_s - needed_s, hi_gap = hi.travel_s - needed_s;
    int kept = 0;  // +1: the low end was kept last, -1: the high end
    while (hi.duration_s - lo.duration_s > resolution_s) {
      const double margin_s = 0.25 * resolution_s;
      const double guess_s = std::clamp(
          (lo.duration_s * hi_gap - hi.duration_s * lo_gap) / (hi_gap - lo_gap),
          lo.duration_s + margin_s, hi.duration_s - margin_s);
      Trial t = solve(guess_s);
      const double gap = t.travel_s - needed_s;
      if (gap >= 0.0) {
        hi = t, hi_gap = gap;
        if (kept == 1) lo_gap *= 0.5;
        kept = 1;
      } else {
        lo = t, lo_gap = gap;
        if (kept == -1) hi_gap *= 0.5;
        kept = -1;
      }
    }
  }
  const TravelProgram longest = travel_program(hi.duration_s, cable, gravity_mps2, intervals);
  out.duration_s = hi.duration_s;
  out.interval_s = hi.duration_s / intervals;
  out.rate_fraction = detail::solve_two_row_lp(longest.c, longest.a).u;
  // Scaled down to the travel asked for where it travels further: the rows are homogeneous, so
  // the swing stays zero.
  double travelled_s = 0.0;
  for (double u : out.rate_fraction) travelled_s += u * out.interval_s;
  if (travelled_s > travel_s) {
    for (double& u : out.rate_fraction) u *= travel_s / travelled_s;
  }
  return out;
}

double reference_duration_s(const ManeuverRequest& r) {
  const double hoist = requested_distance(r, Axis::hoist);
  CableRamp cable{r.start.cable_m, r.end.cable_m,
                  hoist != 0.0 ? yardstick_speed(r, Axis::hoist, hoist) : 0.0};
  double reference = hoist != 0.0 ? std::abs(hoist) / cable.speed_m_s : 0.0;
  for (Axis a : {Axis::slew, Axis::luff}) {
    const double d = requested_distance(r, a);
    if (d == 0.0) continue;
    const double travel_s = std::abs(d) / yardstick_speed(r, a, d);
    reference = std::max(reference,
                         speed_limited_optimum(travel_s, cable, r.model.geometry.gravity_mps2)
                             .duration_s);
  }
  return reference;
}

std::vector<FullSpeedRun> full_speed_runs(const SpeedLimitedOptimum& opt) {
  std::vector<FullSpeedRun> runs;
  const double h = opt.interval_s;
  bool in_run = false;
  for (std::size_t k = 0; k <= opt.rate_fraction.size(); ++k) {
    const double u = k < opt.rate_fraction.size() ? opt.rate_fraction[k] : 0.0;
    const double t = static_cast<double>(k) * h;
    if (u > 0.0 && !in_run) {
      runs.push_back({t + (1.0 - u) * h, t + h});
      in_run = true;
    } else if (u > 0.0) {
      runs.back().end_s = t + u * h;
    } else {
      in_run = false;
    }
  }
  return runs;
}

}  // namespace swingfree
