// A forked run against the one-shot simulation: a copy of one plan's run, taken at a sample no
// later than where a second plan first differs and continued under that plan, must give the bits
// of simulate() on the second plan; the run it was copied from goes on unchanged.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "sim_test_support.hpp"
#include "swingfree/sim/forkable_run.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

using test::CollectSamples;
using test::expect_same_bits;

// Slew and luff rates of a trapezoid each, the luff's last knots moved by `late_s` (from 2.3 s).
JointCommands plan(double late_s) {
  const double d = deg_to_rad(1.0);
  JointCommands c;
  c.of(Axis::slew) = RateProfile({0.0, 0.4, 2.0, 2.4}, {0.0, 10 * d, 10 * d, 0.0});
  c.of(Axis::luff) =
      RateProfile({0.3, 0.8, 2.3 + late_s, 2.9 + late_s}, {0.0, -8 * d, -8 * d, 0.0});
  return c;
}

RunLog one_shot(const CraneModel& model, const JointCommands& c, double sample_hz,
                double duration_s) {
  SimulationOptions o;
  o.sample_hz = sample_hz;
  o.duration_s = duration_s;
  return simulate_run(model, c, test::paper_start(), o);
}

void expect_fork_equals_one_shot(const CraneModel& model) {
  const double sample_hz = 100.0, duration_s = 6.0;
  const std::size_t last = 600;
  const JointCommands base = plan(0.0), changed = plan(0.137);
  const double differ_s = first_difference_s(base, changed);
  ASSERT_DOUBLE_EQ(differ_s, 2.3);  // the luff's coast now ends later
  // The base run up to the fork sample, the copy on under the changed plan.
  const std::size_t fork = static_cast<std::size_t>(std::floor(differ_s * sample_hz + 1e-9));
  ForkableRun run(model, test::paper_start(), sample_hz);
  CollectSamples base_samples;
  ASSERT_EQ(run.run_to(base, fork, false, base_samples), SimulationStatus::completed);
  ForkableRun copy(run);
  EXPECT_EQ(copy.sample_index(), fork);
  CollectSamples forked = base_samples;
  ASSERT_EQ(copy.run_to(changed, last, true, forked), SimulationStatus::completed);
  ASSERT_EQ(run.run_to(base, last, true, base_samples), SimulationStatus::completed);

  const RunLog changed_log = one_shot(model, changed, sample_hz, duration_s);
  const RunLog base_log = one_shot(model, base, sample_hz, duration_s);
  ASSERT_EQ(forked.samples.size(), changed_log.samples.size());
  ASSERT_EQ(base_samples.samples.size(), base_log.samples.size());
  for (std::size_t i = 0; i < forked.samples.size(); ++i) {
    expect_same_bits(forked.samples[i], changed_log.samples[i]);
    expect_same_bits(base_samples.samples[i], base_log.samples[i]);
  }
  // Not by construction: the plans' runs part after the fork.
  EXPECT_NE(forked.samples.back().joint[1], base_samples.samples.back().joint[1]);
}

TEST(ForkableRun, ServoCraneForkedIsTheOneShotRunOfTheChangedPlan) {
  expect_fork_equals_one_shot(paper_servo_model());
}

TEST(ForkableRun, DriveChainEffectsAndDelaysForkedAreTheOneShotRun) {
  CraneModel model = paper_servo_model();
  model.effects.of(Axis::slew).lag_s = 0.05;
  model.effects.of(Axis::slew).backlash = deg_to_rad(0.2);
  model.effects.of(Axis::luff).transport_delay_s = 0.137;
  ASSERT_TRUE(ForkableRun::supports(model));
  expect_fork_equals_one_shot(model);
}

TEST(ForkableRun, SensorEffectsAreNotForked) {
  CraneModel model = paper_servo_model();
  model.effects.sensor_delay_s = 0.045;
  EXPECT_FALSE(ForkableRun::supports(model));
}

TEST(ForkableRun, FirstDifferenceIsWherePiecesStopAgreeing) {
  JointCommands a = plan(0.0);
  EXPECT_TRUE(std::isinf(first_difference_s(a, a)));
  JointCommands b = a;
  b.of(Axis::hoist) = RateProfile({1.5, 1.7}, {0.01, 0.0});
  EXPECT_DOUBLE_EQ(first_difference_s(a, b), 1.5);  // zero before the first knot in both
  b = a;
  const double d = deg_to_rad(1.0);
  b.of(Axis::slew) = RateProfile({0.0, 0.4, 2.0, 2.4}, {0.0, 10 * d, 11 * d, 0.0});
  EXPECT_DOUBLE_EQ(first_difference_s(a, b), 0.4);  // the coast now rises
  b.of(Axis::slew) = RateProfile({0.0, 0.4, 2.1, 2.4}, {0.0, 10 * d, 10 * d, 0.0});
  EXPECT_DOUBLE_EQ(first_difference_s(a, b), 2.0);  // the coast ends later
  // The same ramp on to twice the rate (slopes equal to the bit: both halves scale by 2).
  b.of(Axis::slew) = RateProfile({0.0, 0.8, 2.0, 2.4}, {0.0, 20 * d, 10 * d, 0.0});
  EXPECT_DOUBLE_EQ(first_difference_s(a, b), 0.4);
}

}  // namespace
}  // namespace swingfree
