// A mechanism the library lacks is answered "unexplained", not explained by the nearest effect: a
// hook with a second pendulum swings on after the commands end in a mode the calibrated model's
// pendulum does not have (its first mode mimics a longer cable), while a longer cable, which the
// library has, leaves only noise there.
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

TEST(OutsideLibrary, ALongerCableLeavesOnlyNoiseInTheFreeSwing) {
  independent_crane::Crane truth{paper_servo_model()};
  truth.model.effects.cable_length_offset_m = 0.12;
  const DiagnosisReport r = diagnose_crane(truth);
  std::printf("cable: free swing off the model's mode %.4f deg, noise %.4f deg\n",
              rad_to_deg(r.free_swing_off_mode_rad), rad_to_deg(r.noise_rms_rad));
  ASSERT_FALSE(r.selected.empty());
  EXPECT_EQ(r.selected.front().candidate.effect, EffectId::cable_length);
  EXPECT_FALSE(r.free_swing_mode_missing);
  EXPECT_LT(excess_over_noise_deg(r), rad_to_deg(r.noise_rms_rad));
  EXPECT_FALSE(r.unexplained);
}

}  // namespace
}  // namespace swingfree
