// The held-out figures are what they claim: the reported shrink of the held-out error is what
// the calibrated model gives when it predicts runs it was not fitted on (fresh maneuvers of the
// same crane, and the report's own held-out runs), within 5 percentage points; and the report
// says how many runs each figure rests on.
#include <gtest/gtest.h>

#include <cmath>

#include "diagnosis_cases.hpp"
#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

// RMS over runs and both swing channels of a model's full-chain prediction error.
double full_chain_rms(const CraneModel& model, const std::vector<MeasuredRun>& runs) {
  double sse = 0.0;
  std::size_t n = 0;
  for (const MeasuredRun& run : runs) {
    const RunSignals s = simulate_signals(model, run);
    EXPECT_TRUE(s.completed);
    for (std::size_t k = 0; k < run.size(); ++k) {
      sse += std::pow(s.swing_tangential_rad[k] - run.swing_tangential_rad[k], 2) +
             std::pow(s.swing_radial_rad[k] - run.swing_radial_rad[k], 2);
    }
    n += 2 * run.size();
  }
  return std::sqrt(sse / n);
}

double shrink_pct(const CraneModel& nominal, const CraneModel& calibrated,
                  const std::vector<MeasuredRun>& runs) {
  return 100.0 * (1.0 - full_chain_rms(calibrated, runs) / full_chain_rms(nominal, runs));
}

struct FigureCase {
  const char* name;
  void (*apply)(independent_crane::Crane&);
};

class HeldOutFigure : public ::testing::TestWithParam<FigureCase> {};

TEST_P(HeldOutFigure, IsWhatTheCalibratedModelGivesOnRunsItWasNotFittedOn) {
  const CraneModel nominal = paper_servo_model();
  independent_crane::Crane truth{nominal};
  GetParam().apply(truth);
  testing::SyntheticSpec spec;
  spec.runs = 4;
  spec.seed = 301;
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(truth, spec);
  DiagnosisOptions options;
  options.holdout = {3};
  const DiagnosisReport r = diagnose(nominal, runs, options);
  ASSERT_TRUE(r.significant_gap);
  ASSERT_FALSE(r.selected.empty());
  // One figure on one held-out run.
  EXPECT_EQ(r.heldout_runs, std::vector<std::size_t>{3});

  // Fresh maneuvers of the same crane, never seen by the diagnosis.
  testing::SyntheticSpec fresh = spec;
  fresh.seed = 977;
  const double on_fresh = shrink_pct(nominal, r.calibrated_model, testing::synthetic_runs(truth, fresh));
  // The held-out run, re-simulated with the calibrated model.
  const double on_heldout = shrink_pct(nominal, r.calibrated_model, {runs[3]});
  std::printf("%s: claimed %.1f %%, fresh runs %.1f %%, held-out run re-simulated %.1f %%\n",
              GetParam().name, r.heldout_shrink_pct, on_fresh, on_heldout);
  EXPECT_NEAR(r.heldout_shrink_pct, on_fresh, 5.0);
  EXPECT_NEAR(r.heldout_shrink_pct, on_heldout, 5.0);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, HeldOutFigure,
    ::testing::Values(
        FigureCase{"luff_delay",
                   [](independent_crane::Crane& c) { c.model.effects.of(Axis::luff).transport_delay_s = 0.2; }},
        FigureCase{"cable_and_sensor_delay",
                   [](independent_crane::Crane& c) {
                     c.model.effects.cable_length_offset_m = 0.12;
                     c.model.effects.sensor_delay_s = 0.15;
                   }},
        FigureCase{"hook_pendulum",
                   [](independent_crane::Crane& c) { c.hook = {0.35, 2.0}; }}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace swingfree
