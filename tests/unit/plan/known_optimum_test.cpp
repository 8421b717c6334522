// The optimizer recovers a known optimum: for a small single-axis slew the payload is a linear
// pendulum, whose residual swing after a bang-coast-bang acceleration a(t) is proportional to
// |∫ a(t) exp(iωt) dt| (ω = sqrt(g/L)); e.g. pulses one full period long make it vanish.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"
#include "swingfree/sim/payload.hpp"

namespace swingfree {
namespace {

// |∫ a(t) e^{iωt} dt| / peak rate for a bang-coast-bang profile, in closed form.
double residual_spectrum(const BangCoastBang& b, double omega) {
  const std::complex<double> i(0.0, 1.0);
  const double v = b.peak_rate();
  const std::complex<double> accel = (v / b.tp1_s) * (std::exp(i * omega * b.tp1_s) - 1.0);
  const std::complex<double> decel =
      (v / b.tp2_s) * (std::exp(i * omega * b.tf_s) - std::exp(i * omega * (b.tf_s - b.tp2_s)));
  return std::abs((accel - decel) / (i * omega)) / std::abs(v);
}

TEST(KnownOptimum, SmallSlewOnALinearPendulumEndsSwingFree) {
  ManeuverRequest r;
  r.model = paper_ideal_model();
  r.objective = Objective::residual;
  r.start = {0.0, deg_to_rad(45.0), 1.0};
  r.end = {deg_to_rad(2.0), deg_to_rad(45.0), 1.0};
  const double period = pendulum_period_s(r.model.geometry, 1.0);
  r.max_duration_s = 2.0 * period;  // room for two full-period pulses and no coast
  const ManeuverResult res = optimize(r);
  ASSERT_TRUE(res.plan.of(Axis::slew).active);
  ASSERT_FALSE(res.plan.of(Axis::luff).active);
  const BangCoastBang& b = res.plan.of(Axis::slew).profile;
  const double omega = 2.0 * kPi / period;
  // The closed form agrees that the residual is gone: far below that of half-period pulses.
  const BangCoastBang half{0.5 * period, 0.5 * period, 2.0 * period, b.distance};
  EXPECT_LT(residual_spectrum(b, omega), 0.01 * residual_spectrum(half, omega));
  // The full-period pulse pair, where the closed form's residual vanishes, flown on the core's
  // nonlinear pendulum: what remains is what the linear pendulum leaves out.
  const auto fly_full_pulses = [&](double distance) {
    ManeuverPlan pair;
    AxisManeuver& slew = pair.of(Axis::slew);
    slew.active = true;
    slew.profile = BangCoastBang{period, period, 2.0 * period, distance};
    slew.requested_distance = distance;
    StartConfiguration end = r.start;
    end.slew_rad += distance;
    const MetricsSpec spec = make_metrics_spec(r.model, 2.0 * period, end, r.residual_tolerance_pct,
                                               r.position_tolerance_rad, r.cable_tolerance_m);
    return evaluate_maneuver(r.model, pair.commands(), r.start, spec, r.sample_hz)
        .residual_fraction_tangential_pct;
  };
  const double full_pct = fly_full_pulses(b.distance), half_pct = fly_full_pulses(0.5 * b.distance);
  std::printf("full-period pulses on the core: tangential residual %.4e %% (%.4e %% at half the "
              "distance)\n", full_pct, half_pct);
  // Reversing the slew mirrors the tangential swing, so the remainder has no second-order part:
  // it is third order in the motion, its fraction of the first-order peak second order, and
  // halving the distance quarters it (measured 0.0481 % and 0.0120 %, ratio 3.998).
  EXPECT_LT(full_pct, 0.06);
  EXPECT_NEAR(full_pct / half_pct, 4.0, 0.05);
  EXPECT_LT(res.metrics_model.residual_fraction_tangential_pct, 1.0);
  EXPECT_NEAR(res.metrics_model.final_joint_error[0], 0.0, 1e-9);
}

}  // namespace
}  // namespace swingfree
