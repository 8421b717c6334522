// Measured runs and predicted signals: the local quadratic smoother, the noise estimate, run
// validation, and that the predicted signals are the simulator's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/sim/units.hpp"
#include "synthetic_runs.hpp"

namespace swingfree {
namespace {

TEST(SmoothLocalQuadratic, ReproducesAQuadraticAndItsSlopeExactly) {
  // A local quadratic fit of a quadratic is the quadratic itself, ends included.
  const double hz = 50.0;
  std::vector<double> y;
  for (int k = 0; k < 40; ++k) {
    const double t = k / hz;
    y.push_back(1.5 - 2.0 * t + 3.0 * t * t);
  }
  const SmoothedSignal s = smooth_local_quadratic(y, hz, 4);
  for (int k = 0; k < 40; ++k) {
    const double t = k / hz;
    EXPECT_NEAR(s.value[k], y[k], 1e-12);
    EXPECT_NEAR(s.rate[k], -2.0 + 6.0 * t, 1e-9);
  }
}

TEST(SwingNoise, EstimatesTheStandardDeviationOfWhiteNoiseOnAPendulumSwing) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, deg_to_rad(0.02));
  MeasuredRun run;
  run.sample_hz = 100.0;
  for (int k = 0; k < 3000; ++k) {
    const double t = k / run.sample_hz;
    run.swing_tangential_rad.push_back(deg_to_rad(3.0) * std::sin(3.13 * t) + noise(rng));
    run.swing_radial_rad.push_back(deg_to_rad(1.0) * std::cos(3.13 * t) + noise(rng));
  }
  EXPECT_NEAR(rad_to_deg(swing_noise_rms_rad(run)), 0.02, 0.001);
}

TEST(ValidateRuns, NamesEveryProblem) {
  testing::SyntheticSpec spec;
  spec.runs = 2;
  std::vector<MeasuredRun> runs = testing::synthetic_runs(paper_servo_model(), spec);
  EXPECT_TRUE(validate_runs(runs).empty());

  const auto one = validate_runs({runs[0]});
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].field, "runs");
  EXPECT_NE(one[0].message.find("at least two runs"), std::string::npos);

  std::vector<MeasuredRun> bad = runs;
  bad[1].commands = JointCommands{};  // an all-zero run
  bad[0].swing_radial_rad.pop_back();
  const auto issues = validate_runs(bad);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_EQ(issues[0].field, "runs[0]");
  EXPECT_NE(issues[0].message.find("unequal length"), std::string::npos);
  EXPECT_EQ(issues[1].field, "runs[1]");
  EXPECT_NE(issues[1].message.find("no command"), std::string::npos);
}

TEST(SimulateSignals, AreTheSimulatorsSamplesOnTheRunsGrid) {
  testing::SyntheticSpec spec;
  spec.runs = 1;
  const testing::SyntheticManeuver m = testing::synthetic_maneuvers(spec).front();
  const CraneModel model = paper_servo_model();
  SimulationOptions options;
  options.duration_s = m.duration_s;
  const RunLog log = simulate_run(model, m.commands, m.start, options);
  MeasuredRun run;
  run.commands = m.commands;
  run.start = m.start;
  for (const Sample& s : log.samples) {
    for (int a = 0; a < kAxisCount; ++a) run.joint[a].push_back(s.joint[a]);
    run.swing_tangential_rad.push_back(s.swing_tangential_rad);
    run.swing_radial_rad.push_back(s.swing_radial_rad);
  }
  const RunSignals s = simulate_signals(model, run);
  ASSERT_TRUE(s.completed);
  ASSERT_EQ(s.swing_tangential_rad.size(), run.size());
  for (std::size_t k = 0; k < run.size(); k += 37) {
    EXPECT_DOUBLE_EQ(s.swing_tangential_rad[k], run.swing_tangential_rad[k]);
    EXPECT_DOUBLE_EQ(s.joint[0][k], run.joint[0][k]);
  }
}

TEST(ReplaySignals, OfTheSmoothedMeasuredJointsFollowTheSimulatedSwing) {
  // The payload stage of a run of the model's own crane (flown by the independent engine):
  // replaying the payload on the quantized, smoothed joints must reproduce the logged swing to
  // well within a tenth of a degree, or the payload stage would show a gap that is not there.
  // The logger reads on time here: its timing is the subject of the stage tests.
  testing::SyntheticSpec spec;
  spec.runs = 1;
  spec.sensor.swing_noise_deg = 0.0;
  spec.sensor.jitter_s = 0.0;
  spec.sensor.skew_s = {};
  const CraneModel model = paper_servo_model();
  const MeasuredRun run = testing::synthetic_runs(model, spec).front();
  const RunSignals s = replay_signals(model, smoothed_motion(run).path);
  ASSERT_TRUE(s.completed);
  double peak = 0.0, worst = 0.0;
  for (std::size_t k = 0; k < run.size(); ++k) {
    peak = std::max(peak, std::abs(run.swing_tangential_rad[k]));
    worst = std::max(worst, std::abs(s.swing_tangential_rad[k] - run.swing_tangential_rad[k]));
  }
  EXPECT_GT(rad_to_deg(peak), 2.0);
  EXPECT_LT(rad_to_deg(worst), 0.05);
}

TEST(StableStep, ShrinksWithAFasterMotor) {
  CraneModel m = paper_servo_model();
  EXPECT_DOUBLE_EQ(stable_step_s(m), 0.01);
  // A 0.2 ms motor: its servo sub-step (61 us) would be floored at a sixteenth of 10 ms.
  m.actuators.of(Axis::slew).tau_s = 0.0002;
  EXPECT_DOUBLE_EQ(stable_step_s(m), 16.0 * servo_stable_step_s(m));
  EXPECT_LT(stable_step_s(m), 0.001);
  EXPECT_DOUBLE_EQ(stable_step_s(paper_ideal_model()), 0.01);
}

}  // namespace
}  // namespace swingfree
