// The seed paper's 2x2 experiment (Method 1/2 x optimized on ideal/servo actuators), each result
// flown on the servo model: Tables 4-7 and the paper's central finding.
#include <gtest/gtest.h>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

using test::kMethod1MaxDuration_s;
using test::kMethod2MaxDuration_s;
using test::paper_case;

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
  EXPECT_NEAR(res.duration_s, 4.66, 0.3);
  // The paper's problem fixes the commanded distance: the slew dead-zone (1.36 deg) and, after
  // saturating, the slow creep of the wound-up position loop leave it short.
  EXPECT_LT(rad_to_deg(res.metrics_servo.final_joint_error[0]), -1.0);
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
