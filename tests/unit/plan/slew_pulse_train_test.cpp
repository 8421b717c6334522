// The slew's pulse train on the planar pendulum (slew_pulse_train.hpp) and the slew and luff
// pulses in the plane (slew_luff_pulses.hpp) against an integration of the payload in the
// horizontal plane under the boom tip, and the reason for both: the straight-line optimum
// (reference_duration.hpp) swings on once the boom has turned.
#include "swingfree/plan/slew_pulse_train.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/plan/slew_luff_pulses.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

constexpr double kG = 9.81;
constexpr double kSpeed_rad_s = 13.51 * kPi / 180.0;
constexpr double kBoom_m = 2.37;
const double kLuff_rad = deg_to_rad(45.0);  // where the tip starts

double period_s(double cable_m) { return 2.0 * kPi * std::sqrt(cable_m / kG); }

struct PlanarFlight {
  double travel_rad{0.0};
  double residual_rad{0.0};  // swing amplitude after the move
  double peak_rad{0.0};      // largest swing during the move
  double luff_travel_rad{0.0};
};

// Piecewise-constant rates: the slew at `rate_rad_s` and the luff at `luff_rate_rad_s` until
// `end_s`.
struct RateSegment {
  double end_s;
  double rate_rad_s;
  double luff_rate_rad_s{0.0};
};

// The payload's horizontal position x (complex) under the tip p = R e^(i theta):
// x'' = (g / L) (p - x), the small-swing pendulum in the plane, by classical Runge-Kutta with
// steps of at most 0.1 ms that end on every rate change (a formulation of its own: nothing of
// the mode sums). The tip is kBoom_m cos(luff) from the slew axis, the luff starting at
// kLuff_rad.
PlanarFlight fly_planar(const std::vector<RateSegment>& segments, double cable_m) {
  using Complex = std::complex<double>;
  const double w2 = kG / cable_m;
  struct State {
    Complex x, v;
    double theta, luff;
  };
  const auto tip = [](const State& q) { return std::polar(kBoom_m * std::cos(q.luff), q.theta); };
  PlanarFlight f;
  State s{Complex(kBoom_m * std::cos(kLuff_rad), 0.0), Complex(0.0), 0.0, kLuff_rad};
  double t = 0.0;
  for (const RateSegment& segment : segments) {
    const auto derivative = [&](const State& q) {
      return State{q.v, w2 * (tip(q) - q.x), segment.rate_rad_s, segment.luff_rate_rad_s};
    };
    const auto add = [](const State& q, const State& d, double h) {
      return State{q.x + h * d.x, q.v + h * d.v, q.theta + h * d.theta, q.luff + h * d.luff};
    };
    const int steps = static_cast<int>(std::ceil((segment.end_s - t) / 1e-4));
    const double dt = steps > 0 ? (segment.end_s - t) / steps : 0.0;
    for (int k = 0; k < steps; ++k) {
      const State k1 = derivative(s), k2 = derivative(add(s, k1, 0.5 * dt));
      const State k3 = derivative(add(s, k2, 0.5 * dt)), k4 = derivative(add(s, k3, dt));
      s.x += dt / 6.0 * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
      s.v += dt / 6.0 * (k1.v + 2.0 * k2.v + 2.0 * k3.v + k4.v);
      s.theta += dt * segment.rate_rad_s;
      s.luff += dt * segment.luff_rate_rad_s;
      f.peak_rad = std::max(f.peak_rad, std::abs(s.x - tip(s)) / cable_m);
    }
    t = std::max(t, segment.end_s);
  }
  // At rest the tip stands still: the swing's amplitude from offset and rate.
  const Complex offset = s.x - tip(s);
  f.residual_rad = std::sqrt(std::norm(offset) + std::norm(s.v) / w2) / cable_m;
  f.travel_rad = s.theta;
  f.luff_travel_rad = s.luff - kLuff_rad;
  return f;
}

// Slew and luff pulses from the boom at kLuff_rad, both axes at the slew's speed, an excursion
// of at most 3 deg.
SlewLuffSetup plane_setup(double slew_deg, double luff_deg, double cable_m) {
  SlewLuffSetup s;
  s.slew_travel_rad = deg_to_rad(slew_deg);
  s.slew_speed_rad_s = kSpeed_rad_s;
  s.luff_start_rad = kLuff_rad;
  s.luff_travel_rad = deg_to_rad(luff_deg);
  s.luff_speed_rad_s = kSpeed_rad_s;
  s.max_excursion_rad = deg_to_rad(3.0);
  s.boom_length_m = kBoom_m;
  s.cable_m = cable_m;
  s.gravity_mps2 = kG;
  return s;
}

PlanarFlight fly_plane(const SlewLuffPulses& plan, const SlewLuffSetup& setup) {
  struct Edge {
    double at_s, slew_rad_s, luff_rad_s;
  };
  std::vector<Edge> edges;
  for (const SlewPulse& p : plan.slew) {
    edges.push_back({p.start_s, setup.slew_speed_rad_s, 0.0});
    edges.push_back({p.end_s, -setup.slew_speed_rad_s, 0.0});
  }
  for (std::size_t k = 0; k < plan.luff.size(); ++k) {
    const double rate = luff_pulse_sign(setup, static_cast<int>(k)) * setup.luff_speed_rad_s;
    edges.push_back({plan.luff[k].start_s, 0.0, rate});
    edges.push_back({plan.luff[k].end_s, 0.0, -rate});
  }
  std::sort(edges.begin(), edges.end(),
            [](const Edge& l, const Edge& r) { return l.at_s < r.at_s; });
  std::vector<RateSegment> segments;
  double slew = 0.0, luff = 0.0;
  for (const Edge& e : edges) {
    segments.push_back({e.at_s, slew, luff});
    slew += e.slew_rad_s;
    luff += e.luff_rad_s;
  }
  return fly_planar(segments, setup.cable_m);
}

double plan_end_s(const SlewLuffPulses& plan) {
  return std::max(plan.slew.empty() ? 0.0 : plan.slew.back().end_s, plan.luff.back().end_s);
}

PlanarFlight fly_train(const std::vector<SlewPulse>& train, double cable_m) {
  std::vector<RateSegment> segments;
  for (const SlewPulse& p : train) {
    segments.push_back({p.start_s, 0.0});
    segments.push_back({p.end_s, kSpeed_rad_s});
  }
  return fly_planar(segments, cable_m);
}

// The straight-line optimum flown on the circle: the swing excited as the slew starts keeps its
// plane while the boom turns, so the stop, tangential to the turned boom, cannot cancel it. What
// remains grows with the angle turned: about the angle (rad) times the swing, 1 % of the peak
// already at one degree.
TEST(SlewPulseTrain, TheStraightLineOptimumSwingsOnOnceTheBoomHasTurned) {
  const double cable_m = 1.0;
  double previous_pct = 0.0;
  for (double travel_deg : {1.0, 2.0, 5.0, 20.0}) {
    const double travel_rad = deg_to_rad(travel_deg);
    const SpeedLimitedOptimum opt =
        speed_limited_optimum(travel_rad / kSpeed_rad_s, CableRamp{cable_m, cable_m, 0.0}, kG);
    std::vector<RateSegment> segments;
    for (std::size_t k = 0; k < opt.rate_fraction.size(); ++k) {
      segments.push_back({opt.interval_s * static_cast<double>(k + 1),
                          kSpeed_rad_s * opt.rate_fraction[k]});
    }
    const PlanarFlight f = fly_planar(segments, cable_m);
    const double pct = 100.0 * f.residual_rad / f.peak_rad;
    std::printf("straight-line optimum of %4.1f deg on the circle: %.2f %% of the peak\n",
                travel_deg, pct);
    EXPECT_GT(pct, 0.5 * travel_rad * 100.0) << travel_deg;
    EXPECT_GT(pct, previous_pct) << travel_deg;
    previous_pct = pct;
  }
}

TEST(SlewPulseTrain, LeavesThePlanarPendulumAtRest) {
  for (double cable_m : {0.5, 1.0, 1.5}) {
    for (double travel_deg : {1.0, 5.0, 20.0, 40.0, 120.0, 180.0}) {
      const double travel_rad = deg_to_rad(travel_deg);
      const auto train = slew_pulse_train(-travel_rad, kSpeed_rad_s, cable_m, kG);
      ASSERT_TRUE(train.has_value()) << travel_deg;
      const PlanarFlight f = fly_train(*train, cable_m);
      const double travel_s = travel_rad / kSpeed_rad_s, period = period_s(cable_m);
      const double excess = (train->back().end_s - travel_s) / period;
      std::printf("cable %.1f m, %5.1f deg: D + %.3f T, residual %.1e of the peak\n", cable_m,
                  travel_deg, excess, f.residual_rad / f.peak_rad);
      EXPECT_NEAR(f.travel_rad, travel_rad, 1e-9);
      EXPECT_LT(f.residual_rad, 1e-6 * f.peak_rad) << travel_deg;
      EXPECT_LT(slew_pulse_residual(*train, kSpeed_rad_s, cable_m, kG), 1e-8);
      EXPECT_EQ(train->front().start_s, 0.0);
      // Never shorter than the travel, and within a period of it: a first pulse, a period of
      // pulses and gaps that cancels both modes, then the rest.
      EXPECT_GE(excess, 0.0);
      EXPECT_LE(excess, 1.0);
    }
  }
}

// Long slews settle near D + T/3 (the unity-magnitude shaper's excess per move); short ones need
// close to a full period where the straight line's optimum needs (D + T) / 2.
TEST(SlewPulseTrain, ExcessOverTheTravelTime) {
  const double period = period_s(1.0);
  const auto excess_of = [&](double travel_deg) {
    const double travel_rad = deg_to_rad(travel_deg);
    return (slew_pulse_train(travel_rad, kSpeed_rad_s, 1.0, kG)->back().end_s -
            travel_rad / kSpeed_rad_s) / period;
  };
  EXPECT_NEAR(excess_of(120.0), 1.0 / 3.0, 0.05);
  EXPECT_NEAR(excess_of(180.0), 1.0 / 3.0, 0.05);
  EXPECT_GT(excess_of(2.0), 0.9);
  EXPECT_GT(excess_of(5.0), excess_of(20.0));
}

TEST(SlewLuffPulses, LeaveThePlanarPendulumAtRest) {
  for (double cable_m : {0.5, 1.0, 1.5}) {
    for (const auto& [slew_deg, luff_deg] : {std::pair{3.0, 0.0}, {10.0, 0.0}, {20.0, 0.0},
                                             {40.0, 0.0}, {-30.0, 20.0}, {60.0, -25.0},
                                             {5.0, 30.0}, {0.0, 30.0}, {0.0, -25.0}}) {
      const SlewLuffSetup setup = plane_setup(slew_deg, luff_deg, cable_m);
      const auto plan = slew_luff_pulses(setup);
      ASSERT_TRUE(plan.has_value()) << slew_deg << " " << luff_deg;
      const PlanarFlight f = fly_plane(*plan, setup);
      std::printf("cable %.1f m, slew %5.1f deg, luff %5.1f deg: ends %.3f s, residual %.1e\n",
                  cable_m, slew_deg, luff_deg, plan_end_s(*plan), f.residual_rad / f.peak_rad);
      EXPECT_NEAR(f.travel_rad, std::abs(setup.slew_travel_rad), 1e-9);
      EXPECT_NEAR(f.luff_travel_rad, setup.luff_travel_rad, 1e-9);
      EXPECT_LT(f.residual_rad, 1e-6 * f.peak_rad) << slew_deg << " " << luff_deg;
      EXPECT_LT(slew_luff_residual(setup, *plan), 1e-8);
      if (luff_deg == 0.0) {  // an excursion: out, then back as far, within its bound
        ASSERT_EQ(plan->luff.size(), 2u);
        const double out_rad = (plan->luff[0].end_s - plan->luff[0].start_s) * kSpeed_rad_s;
        EXPECT_LE(out_rad, setup.max_excursion_rad + 1e-9);
        EXPECT_LE(plan->luff[0].end_s, plan->luff[1].start_s + 1e-9);
      }
    }
  }
}

// A luff alone moves the tip radially at boom sin(luff) times its rate: the joint's
// straight-line optimum (equal speed steps half a period apart) kicks the payload unequally at
// its start and stop once the luff sweeps a wide angle, and swings on beyond the 1 % tolerance;
// the pulses solved in the plane do not.
TEST(SlewLuffPulses, ALuffAloneOverAWideAngleNeedsItsOwnGeometry) {
  const double cable_m = 1.0;
  for (double luff_deg : {-25.0, 30.0}) {
    const SlewLuffSetup setup = plane_setup(0.0, luff_deg, cable_m);
    const SpeedLimitedOptimum opt =
        speed_limited_optimum(std::abs(setup.luff_travel_rad) / kSpeed_rad_s,
                              CableRamp{cable_m, cable_m, 0.0}, kG);
    std::vector<RateSegment> segments;
    for (std::size_t k = 0; k < opt.rate_fraction.size(); ++k) {
      segments.push_back({opt.interval_s * static_cast<double>(k + 1), 0.0,
                          std::copysign(kSpeed_rad_s, luff_deg) * opt.rate_fraction[k]});
    }
    const PlanarFlight straight = fly_planar(segments, cable_m);
    const auto plan = slew_luff_pulses(setup);
    ASSERT_TRUE(plan.has_value()) << luff_deg;
    const PlanarFlight planned = fly_plane(*plan, setup);
    const double straight_pct = 100.0 * straight.residual_rad / straight.peak_rad;
    std::printf("luff %+.0f deg from 45: joint-space optimum %.2f %% of the peak, in the plane "
                "%.1e %%\n", luff_deg, straight_pct,
                100.0 * planned.residual_rad / planned.peak_rad);
    // The optimum travels within 1e-6 of the travel asked for (reference_duration.hpp).
    EXPECT_NEAR(straight.luff_travel_rad, setup.luff_travel_rad,
                1e-6 * std::abs(setup.luff_travel_rad));
    EXPECT_GT(straight_pct, 1.0) << luff_deg;
    EXPECT_LT(planned.residual_rad, 1e-6 * planned.peak_rad) << luff_deg;
  }
}

// With the radial motion the tip can follow the chord instead of the circle, and a slew alone
// takes what the straight line's optimum takes where the pulses on the circle need up to a
// period more.
TEST(SlewLuffPulses, ASlewAloneEndsWithTheStraightLinesOptimumWhereTheCircleNeedsMore) {
  const double cable_m = 1.0, period = period_s(cable_m);
  for (double slew_deg : {3.0, 10.0, 20.0}) {
    const SlewLuffSetup setup = plane_setup(slew_deg, 0.0, cable_m);
    const auto plan = slew_luff_pulses(setup);
    ASSERT_TRUE(plan.has_value()) << slew_deg;
    const double straight_s =
        speed_limited_optimum(setup.slew_travel_rad / kSpeed_rad_s,
                              CableRamp{cable_m, cable_m, 0.0}, kG).duration_s;
    const double circle_s =
        slew_pulse_train(setup.slew_travel_rad, kSpeed_rad_s, cable_m, kG)->back().end_s;
    std::printf("%4.1f deg: with the excursion %.3f s, straight line %.3f s, circle %.3f s\n",
                slew_deg, plan_end_s(*plan), straight_s, circle_s);
    EXPECT_LE(plan_end_s(*plan), straight_s + 0.01) << slew_deg;
    EXPECT_LT(plan_end_s(*plan), circle_s - 0.3 * period) << slew_deg;
  }
}

}  // namespace
}  // namespace swingfree
