// Withheld-effect validation: runs of the independent engine with one library effect on (seeded
// random parameters, several maneuvers each way, the engine's logger), diagnosed against the
// nominal model that lacks it. The right effect must rank first, `where` must name its stage (and
// axis), the fit must recover its parameters and the held-out error above what even the true
// model misses must shrink by at least 80 %. The full sweep is scripts/confusion_matrix.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/units.hpp"
#include "synthetic_runs.hpp"
#include "withheld_effects.hpp"

namespace swingfree {
namespace {

std::string param_list(const CandidateScore& s) {
  std::string out;
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    out += " " + s.candidate.params[i].name + "=" + std::to_string(s.values[i]);
  }
  return out;
}

// Shrink (%) of the held-out error above what even the true model misses (the noise and the
// logger's late reading, `floor`): the part of the gap a diagnosis can remove.
double removable_shrink_pct(const DiagnosisReport& r, double floor) {
  auto above = [&](double rms) { return std::sqrt(std::max(0.0, rms * rms - floor * floor)); };
  return 100.0 * (1.0 - above(r.heldout_rms_after_rad) / above(r.heldout_rms_before_rad));
}

void expect_recovered(const testing::WithheldEffect& w, const DiagnosisReport& r,
                      const std::vector<MeasuredRun>& runs, const testing::SyntheticSpec& spec) {
  ASSERT_FALSE(r.selected.empty()) << "no effect found";
  const CandidateScore& top = r.selected.front();
  EXPECT_EQ(top.candidate.effect, w.effect) << top.candidate.label();
  EXPECT_EQ(r.candidates.front().candidate.label(), top.candidate.label());
  if (w.axis) {
    ASSERT_TRUE(top.candidate.axis.has_value());
    EXPECT_EQ(*top.candidate.axis, *w.axis);
  }
  // Where: the stage the effect acts in and, for an actuator, its axis.
  const GapCell& where = r.nominal.where();
  EXPECT_EQ(where.stage, effect_stage(w.effect)) << stage_name(where.stage);
  if (w.axis) {
    EXPECT_EQ(where.channel, axis_channel(*w.axis));
  }
  if (top.candidate.effect == w.effect) {
    for (std::size_t i = 0; i < top.values.size(); ++i) {
      const auto it = w.values.find(top.candidate.params[i].name);
      ASSERT_NE(it, w.values.end()) << top.candidate.params[i].name;
      EXPECT_NEAR(top.values[i], it->second.value, it->second.tolerance)
          << top.candidate.params[i].name << param_list(top);
    }
  }
  EXPECT_GE(removable_shrink_pct(r, testing::logger_floor(runs, spec.sensor).pooled_rad), 80.0)
      << "held-out " << rad_to_deg(r.heldout_rms_before_rad) << " -> "
      << rad_to_deg(r.heldout_rms_after_rad) << " deg";
  EXPECT_GE(top.confidence, 0.5);
}

// Four runs of w's crane (maneuver seed `seed`) that saturate its slew both ways, less the run
// `left_out` if it is one of them, diagnosed against `nominal`; expects w recovered.
DiagnosisReport expect_recovered_from_saturating_slew(const CraneModel& nominal,
                                                      const testing::WithheldEffect& w,
                                                      std::uint32_t seed, int left_out = -1) {
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = seed;
  spec.min_peak_rate[0] = testing::saturating_peak_rate(w.truth, Axis::slew);
  std::vector<MeasuredRun> runs = testing::synthetic_runs(w.truth, spec);
  if (left_out >= 0 && left_out < spec.runs) runs.erase(runs.begin() + left_out);
  const DiagnosisReport r = diagnose(nominal, runs);
  expect_recovered(w, r, runs, spec);
  return r;
}

class WithheldEffect : public ::testing::TestWithParam<int> {};

TEST_P(WithheldEffect, IsNamedLocatedFittedAndShrinksTheHeldOutGap) {
  const EffectId effect = static_cast<EffectId>(GetParam());
  const CraneModel nominal = paper_servo_model();
  std::mt19937 rng(100u + static_cast<unsigned>(GetParam()));
  const testing::WithheldEffect w = testing::withhold(effect, Axis::slew, nominal, rng);
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 200u + static_cast<unsigned>(GetParam());
  // A servo's amplifier bias shows only while its amplifier saturates (below that the slew follows
  // its command within 0.01 deg): every run of its case drives the slew past that, so that every
  // fold sees the bias.
  spec.min_peak_rate[static_cast<int>(Axis::slew)] = testing::revealing_peak_rate(effect, Axis::slew, nominal);
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(w.truth, spec);
  const DiagnosisReport r = diagnose(nominal, runs);
  EXPECT_TRUE(r.significant_gap);
  expect_recovered(w, r, runs, spec);
}

// The library's effects that exist on the servo nominal model.
std::vector<int> servo_effects() {
  std::vector<int> out;
  for (int e = 0; e < kEffectCount; ++e) {
    if (testing::applicable(static_cast<EffectId>(e), paper_servo_model())) out.push_back(e);
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Library, WithheldEffect, ::testing::ValuesIn(servo_effects()),
                         [](const auto& info) {
                           return std::string(effect_name(static_cast<EffectId>(info.param)));
                         });

TEST(WithheldEffectOnIdealActuators, SaturationIsTheDriveChainsRateLimit) {
  // The ideal nominal model has no servo: saturation is fitted as the drive chain's rate limit.
  const CraneModel nominal = paper_ideal_model();
  std::mt19937 rng(5);
  const testing::WithheldEffect w =
      testing::withhold(EffectId::speed_saturation, Axis::slew, nominal, rng);
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 21;
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(w.truth, spec);
  const DiagnosisReport r = diagnose(nominal, runs);
  expect_recovered(w, r, runs, spec);
}

TEST(WithheldEffectOnIdealActuators, AServoCraneIsTheServoModelWithItsOwnLimits) {
  // A crane with servos against ideal actuators: its slew saturates, winds up and creeps, which
  // only the servo model reproduces. Its amplifier limits differ from the model's servo fields
  // (+-10 V): they come from the data. Every run saturates the slew both ways.
  const CraneModel nominal = paper_ideal_model();
  testing::WithheldEffect w;
  w.effect = EffectId::servo_model;
  w.axis = Axis::slew;
  w.truth = paper_servo_model();
  w.truth.actuators.of(Axis::slew).v_max_V = 7.5;
  w.truth.actuators.of(Axis::slew).v_min_V = -7.0;
  w.values = {{"v_max", {7.5, 0.3}}, {"v_min", {-7.0, 0.3}}};
  const DiagnosisReport r = expect_recovered_from_saturating_slew(nominal, w, 23);
  EXPECT_EQ(r.calibrated_model.actuators.model, ActuatorModel::servo);
}

TEST(MissingMechanism, ANominalWithoutSpeedLimitsGetsTheCranesBothWays) {
  // The nominal servo model has no slew limits; the crane has the paper's (+-10 V). Every run
  // saturates the slew both ways, most of them barely: each limit's kink lies a few per cent of
  // its range from the speed the runs reach, between the coarse scan's points.
  CraneModel nominal = paper_servo_model();
  nominal.actuators.of(Axis::slew).v_max_V = 1000.0;
  nominal.actuators.of(Axis::slew).v_min_V = -1000.0;
  testing::WithheldEffect w;
  w.effect = EffectId::speed_saturation;
  w.axis = Axis::slew;
  w.truth = paper_servo_model();
  w.values = {{"v_max", {10.0, 0.3}}, {"v_min", {-10.0, 0.3}}};
  expect_recovered_from_saturating_slew(nominal, w, 1037);
  // These three runs put the lower limit's kink 3 % of its range from the range's end, closer
  // than the polish's initial step: the polish must not lose it.
  expect_recovered_from_saturating_slew(nominal, w, 3037, 1);
}

TEST(ForwardSelection, RecoversACombinationOfTwoEffects) {
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  truth.effects.of(Axis::slew).transport_delay_s = 0.2;
  truth.effects.swing_damping_per_s = 0.25;
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 31;
  const DiagnosisReport r = diagnose(nominal, testing::synthetic_runs(truth, spec));
  ASSERT_EQ(r.selected.size(), 2u);
  std::vector<std::string> labels;
  for (const auto& s : r.selected) labels.push_back(s.candidate.label());
  std::sort(labels.begin(), labels.end());
  EXPECT_EQ(labels[0], "swing_damping");
  EXPECT_EQ(labels[1], "transport_delay(slew)");
  for (const auto& s : r.selected) {
    const double truth_value = s.candidate.effect == EffectId::swing_damping ? 0.25 : 0.2;
    EXPECT_NEAR(s.values[0], truth_value, 0.03) << s.candidate.label();
  }
  // The second effect improved on the first, held out.
  EXPECT_LT(r.selected[1].heldout_rms_after_rad, r.selected[0].heldout_rms_after_rad);
  EXPECT_GE(r.heldout_shrink_pct, 80.0);
  EXPECT_LT(r.unexplained_pct, 20.0);
}

TEST(ForwardSelection, RefitsTwoEffectsOfOneAxisTogether) {
  // Saturation fitted alone absorbs part of a delay on the same axis and explains little of the
  // full chain by itself: it is kept on trial, the delay confirms it and re-fits both, and no third
  // effect is needed to mop up the bias.
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  truth.effects.of(Axis::slew).transport_delay_s = 0.15;
  truth.actuators.of(Axis::slew).v_max_V = 6.5;
  truth.actuators.of(Axis::slew).v_min_V = -6.5;
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 31;
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(truth, spec);
  const DiagnosisReport r = diagnose(nominal, runs);
  ASSERT_EQ(r.selected.size(), 2u);
  EXPECT_EQ(r.selected[0].candidate.label(), "speed_saturation(slew)");
  EXPECT_EQ(r.selected[1].candidate.label(), "transport_delay(slew)");
  // Both limits, re-fitted with the delay: the runs drive the slew both ways into saturation.
  ASSERT_EQ(r.selected[0].identified.size(), 2u);
  EXPECT_TRUE(r.selected[0].identified[0]);
  EXPECT_TRUE(r.selected[0].identified[1]);
  EXPECT_NEAR(r.selected[0].values[0], 6.5, 0.2);
  EXPECT_NEAR(r.selected[0].values[1], -6.5, 0.2);
  EXPECT_NEAR(r.selected[1].values[0], 0.15, 0.01);
  EXPECT_NEAR(r.calibrated_model.actuators.of(Axis::slew).v_max_V, 6.5, 0.2);
  // Down to 1.5 times what even the true model misses (noise and the logger's timing).
  EXPECT_LT(r.heldout_rms_after_rad, 1.5 * testing::logger_floor(runs, spec.sensor).pooled_rad);
}

TEST(NoEffect, GivesAnEmptyVerdict) {
  const CraneModel nominal = paper_servo_model();
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 41;
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(nominal, spec);
  const DiagnosisReport r = diagnose(nominal, runs);
  EXPECT_FALSE(r.significant_gap);
  EXPECT_TRUE(r.selected.empty());
  // The sensor noise and the logger's late reading of the swing.
  EXPECT_NEAR(r.heldout_rms_before_rad, testing::logger_floor(runs, spec.sensor).pooled_rad,
              deg_to_rad(0.003));
  EXPECT_NEAR(rad_to_deg(r.noise_rms_rad), 0.02, 0.002);
  EXPECT_DOUBLE_EQ(r.heldout_rms_after_rad, r.heldout_rms_before_rad);
}

TEST(ExplicitHoldout, ScoresOnlyTheHeldOutRuns) {
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  truth.effects.sensor_delay_s = 0.15;
  testing::SyntheticSpec spec;
  spec.runs = 3;
  spec.seed = 51;
  DiagnosisOptions options;
  options.holdout = {2};
  const DiagnosisReport r = diagnose(nominal, testing::synthetic_runs(truth, spec), options);
  EXPECT_FALSE(r.leave_one_out);
  EXPECT_EQ(r.heldout_runs, std::vector<std::size_t>{2});
  ASSERT_FALSE(r.selected.empty());
  EXPECT_EQ(r.selected.front().candidate.effect, EffectId::sensor_delay);
  EXPECT_GE(r.heldout_shrink_pct, 80.0);
}

TEST(MixedSampleRates, AreDiagnosedEachOnItsOwnGrid) {
  // Two runs logged at 100 Hz and two at 40 Hz, of different lengths: a damping effect is still
  // found and fitted.
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  truth.effects.swing_damping_per_s = 0.2;
  testing::SyntheticSpec fast, slow;
  fast.runs = slow.runs = 2;
  fast.seed = 71;
  slow.seed = 72;
  slow.sensor.sample_hz = 40.0;
  slow.residual_s = 6.0;
  std::vector<MeasuredRun> runs = testing::synthetic_runs(truth, fast);
  for (MeasuredRun& r : testing::synthetic_runs(truth, slow)) runs.push_back(std::move(r));
  ASSERT_NE(runs[0].size(), runs[2].size());
  const DiagnosisReport r = diagnose(nominal, runs);
  ASSERT_FALSE(r.selected.empty());
  EXPECT_EQ(r.selected.front().candidate.effect, EffectId::swing_damping);
  EXPECT_NEAR(r.selected.front().values[0], 0.2, 0.02);
  EXPECT_GE(r.heldout_shrink_pct, 80.0);
}

TEST(ValidateDiagnosis, RejectsHoldoutsThatLeaveNothingToFitOn) {
  testing::SyntheticSpec spec;
  spec.runs = 2;
  const auto runs = testing::synthetic_runs(paper_servo_model(), spec);
  DiagnosisOptions options;
  options.holdout = {0, 1};
  const auto issues = validate_diagnosis(runs, options);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, "holdout");
  options.holdout = {5};
  EXPECT_EQ(validate_diagnosis(runs, options).front().field, "holdout[0]");
  EXPECT_THROW(diagnose(paper_servo_model(), {runs[0]}), std::invalid_argument);
}

}  // namespace
}  // namespace swingfree
