// The seed paper's 2x2 experiment (Method 1/2 x optimized on ideal/servo actuators), each result
// flown on the servo model: Tables 4-7 and the paper's central finding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

using test::kMethod1MaxDuration_s;
using test::kMethod2MaxDuration_s;
using test::paper_case;

// The paper's problem fixes the commanded distance, so the slew servo (Table 2: KI 0.005 V/deg,
// Kp 0.05 V/(deg/s), Km 145 (deg/s)/V, tau 0.01 s, Vdz 0.35 V, Vb -0.33 V, N 100) leaves the
// slew short of its target. Derivation (docs/physics.md, "Rest state"): a joint at rest needs
// |KI e + Vb| <= Vdz, e the command minus motor angle, so a positive move stops at the latest
// where Vc enters the dead band, (Vdz - Vb) / (KI N) = 1.36 deg short. A move that saturated
// wound the integral path up and approaches that edge from outside the band, where the loop is
// linear: the error decays onto the edge on the slow root of tau s^2 + (1 + Km Kp) s + Km KI,
// e(t) - edge = (e(t0) - edge) exp(-lambda (t - t0)). A move that did not wind up rests inside
// the band, between 1.36 deg short and (Vdz + Vb) / (KI N) = 0.04 deg beyond.
void expect_slew_short_by_dead_zone_and_creep(const ManeuverResult& res) {
  const double ki = 0.005, kp = 0.05, km = 145.0, tau = 0.01, v_dz = 0.35, v_b = -0.33, n = 100;
  const double short_edge_deg = -(v_dz - v_b) / (ki * n), beyond_edge_deg = (v_dz + v_b) / (ki * n);
  const double b = 1.0 + km * kp, c = km * ki;
  const double lambda = (b - std::sqrt(b * b - 4.0 * tau * c)) / (2.0 * tau);  // 0.0879 1/s
  // Held error: the largest over the 100 Hz samples from one period after tf, which for a slew
  // creeping onto its edge is the first of them; final error: at tf + 4 periods, interpolated.
  const double period = 2.0 * kPi * std::sqrt(1.0 / 9.81);
  const double t_hold = std::ceil((res.duration_s + period) * 100.0) / 100.0;
  const double t_end = res.duration_s + 4.0 * period;
  const double final_deg = rad_to_deg(res.metrics_servo.final_joint_error[0]);
  const double held_deg = rad_to_deg(res.metrics_servo.held_joint_error[0]);
  if (held_deg > std::abs(final_deg) + 1e-9) {
    // Still creeping: short of the target by more than the edge.
    const double predicted_deg =
        short_edge_deg + (-held_deg - short_edge_deg) * std::exp(-lambda * (t_end - t_hold));
    std::printf("slew creeps: %.6f deg short one period after tf, %.9f deg at the window end "
                "(predicted %.9f)\n", held_deg, -final_deg, -predicted_deg);
    // Measured 7e-8 deg: the linear interpolation of the final error between samples, at most
    // lambda^2 |e - edge| h^2 / 8 = 7e-8 deg for h = 10 ms.
    EXPECT_NEAR(final_deg, predicted_deg, 2e-7);
    EXPECT_LT(final_deg, short_edge_deg);
  } else {
    std::printf("slew at rest %.9f deg short\n", -final_deg);
    EXPECT_GE(final_deg, short_edge_deg - 1e-6);
    EXPECT_LE(final_deg, beyond_edge_deg + 1e-6);
  }
}

TEST(PaperExperiment, Method2OptimizedOnIdealActuatorsSwingsOnTheServo) {
  const ManeuverResult res =
      optimize(paper_case(paper_ideal_model(), Saturation::allowed, kMethod2MaxDuration_s));
  // Swing-free on the model it was optimized on ...
  EXPECT_LT(res.metrics_model.max_residual_fraction_pct(), 1.0);
  // ... but it commands beyond the servo's saturated speed, and the servo leaves it swinging
  // (paper Table 7: 75 % / 36 %).
  EXPECT_TRUE(res.metrics_servo.any_saturated());
  EXPECT_GE(res.metrics_servo.max_residual_fraction_pct(), 10.0);
  EXPECT_NEAR(res.duration_s, 4.56, 0.2);
}

TEST(PaperExperiment, Method2OptimizedOnTheServoIsSwingFree) {
  const ManeuverResult res =
      optimize(paper_case(paper_servo_model(), Saturation::allowed, kMethod2MaxDuration_s));
  EXPECT_LE(res.metrics_servo.residual_fraction_tangential_pct, 1.0);
  EXPECT_LE(res.metrics_servo.residual_fraction_radial_pct, 1.0);
  // Paper Table 6: 4.66 s. Γ's minima are near-equal at durations 4.2-4.7 s; the lowest one the
  // default search finds (Γ 0.00022 rad s, measured 4.70 s) lies at the paper's duration.
  EXPECT_NEAR(res.duration_s, 4.66, 0.2);
  expect_slew_short_by_dead_zone_and_creep(res);
}

TEST(PaperExperiment, Method1IsSwingFreeEitherWay) {
  for (const CraneModel& model : {paper_ideal_model(), paper_servo_model()}) {
    const ManeuverResult res =
        optimize(paper_case(model, Saturation::avoid, kMethod1MaxDuration_s));
    EXPECT_LE(res.metrics_servo.residual_fraction_tangential_pct, 2.0);
    EXPECT_LE(res.metrics_servo.residual_fraction_radial_pct, 2.0);
    EXPECT_FALSE(res.metrics_servo.any_saturated());
    EXPECT_NEAR(res.duration_s, 5.8, 0.15);
    for (int a = 0; a < 2; ++a) {
      const AxisManeuver& m = res.plan.axis[a];
      EXPECT_LE(std::abs(m.profile.peak_rate()),
                speed_limit(paper_case(model, Saturation::avoid, 5.9), static_cast<Axis>(a),
                            m.profile.distance) *
                    (1.0 + 1e-9));
    }
  }
}

TEST(PaperExperiment, ThreeAxesWithHoisting) {
  ManeuverRequest r = paper_case(paper_servo_model(), Saturation::allowed, 8.0);
  r.start = {deg_to_rad(-20.0), deg_to_rad(40.0), 1.2};
  r.end = {deg_to_rad(50.0), deg_to_rad(70.0), 0.95};
  const ManeuverResult res = optimize(r);
  ASSERT_TRUE(res.plan.of(Axis::hoist).active);
  EXPECT_NEAR(res.plan.of(Axis::hoist).profile.distance, -0.25, 1e-12);
  EXPECT_LE(res.metrics_servo.residual_fraction_tangential_pct, 1.0);
  EXPECT_LE(res.metrics_servo.residual_fraction_radial_pct, 1.0);
  EXPECT_NEAR(res.metrics_servo.final_joint_error[2], 0.0, r.cable_tolerance_m);
}

}  // namespace
}  // namespace swingfree
