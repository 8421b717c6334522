// A mechanism the library lacks is answered "unexplained", not explained by the nearest effect: a
// hook with a second pendulum swings on after the commands end in a mode the calibrated model's
// pendulum does not have (its first mode mimics a longer cable), and an elastic boom tip lets the
// cable's top lag the boom during the motion (its first mode, too, is a longer cable), while a
// longer cable, which the library has, leaves only noise in either test.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_cases.hpp"
#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

DiagnosisReport diagnose_crane(const independent_crane::Crane& truth) {
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 301;
  DiagnosisOptions options;
  options.holdout = {3};
  return diagnose(paper_servo_model(), testing::synthetic_runs(truth, spec), options);
}

double excess_over_noise_deg(const DiagnosisReport& r) {
  const double a = rad_to_deg(r.free_swing_off_mode_rad), n = rad_to_deg(r.noise_rms_rad);
  return std::sqrt(std::max(0.0, a * a - n * n));
}

TEST(OutsideLibrary, AHookPendulumIsUnexplainedInThePayloadStage) {
  independent_crane::Crane truth{paper_servo_model()};
  truth.hook = {0.35, 2.0};
  const DiagnosisReport r = diagnose_crane(truth);
  std::printf("hook: free swing off the model's mode %.4f deg, noise %.4f deg\n",
              rad_to_deg(r.free_swing_off_mode_rad), rad_to_deg(r.noise_rms_rad));
  ASSERT_TRUE(r.significant_gap);
  EXPECT_TRUE(r.free_swing_mode_missing);
  EXPECT_GT(excess_over_noise_deg(r), 0.03);
  EXPECT_TRUE(r.unexplained);
  EXPECT_EQ(r.unexplained_where.stage, Stage::payload);
  EXPECT_EQ(r.unexplained_where.phase, Phase::residual);
}

// The tip (a mass on a spring at the cable's top, 2 Hz unloaded, load / tip mass 0.5) yields to
// the boom's acceleration a by c a: c is its own 1 / w^2 when the load is left behind and
// (1 + load / tip mass) / w^2 when the load is carried along; the boom's moves lie between.
TEST(OutsideLibrary, AnElasticBoomTipIsUnexplainedInThePayloadStageDuringTheMotion) {
  independent_crane::Crane truth{paper_servo_model()};
  const double w = 2.0 * 3.141592653589793 * 2.0, mass_ratio = 0.5;
  truth.boom_tip = {2.0, 0.03, mass_ratio};
  const DiagnosisReport r = diagnose_crane(truth);
  std::printf("tip: compliance %.5f s^2 slew, %.5f s^2 luff (1 / w^2 = %.5f), %.4f deg of swing, "
              "noise %.4f deg\n",
              r.tip_compliance_s2[0], r.tip_compliance_s2[1], 1.0 / (w * w),
              rad_to_deg(r.tip_compliance_swing_rad), rad_to_deg(r.noise_rms_rad));
  ASSERT_TRUE(r.significant_gap);
  EXPECT_TRUE(r.tip_compliance_missing);
  for (double c : r.tip_compliance_s2) {
    EXPECT_GT(c, 1.0 / (w * w));
    EXPECT_LT(c, (1.0 + mass_ratio) / (w * w));
  }
  EXPECT_TRUE(r.unexplained);
  EXPECT_EQ(r.unexplained_where.stage, Stage::payload);
}

TEST(OutsideLibrary, ALongerCableIsNamedAndLeavesNoModeMissing) {
  independent_crane::Crane truth{paper_servo_model()};
  truth.model.effects.cable_length_offset_m = 0.12;
  const DiagnosisReport r = diagnose_crane(truth);
  std::printf("cable: free swing off the model's mode %.4f deg, tip compliance %.4f deg of "
              "swing, noise %.4f deg\n",
              rad_to_deg(r.free_swing_off_mode_rad), rad_to_deg(r.tip_compliance_swing_rad),
              rad_to_deg(r.noise_rms_rad));
  ASSERT_FALSE(r.selected.empty());
  EXPECT_EQ(r.selected.front().candidate.effect, EffectId::cable_length);
  EXPECT_FALSE(r.free_swing_mode_missing);
  EXPECT_LT(excess_over_noise_deg(r), rad_to_deg(r.noise_rms_rad));
  EXPECT_FALSE(r.tip_compliance_missing);
  EXPECT_FALSE(r.unexplained);
}

}  // namespace
}  // namespace swingfree
