// Payload and sensor effects, and the payload-only replay, against closed forms and against the
// full simulation.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/payload_replay.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

RunLog free_swing(const CraneModel& model, double duration_s) {
  SimulationOptions o;
  o.duration_s = duration_s;
  return simulate_run(model, JointCommands{}, test::paper_start(), o);
}

double tangential(const Sample& s) { return s.swing_tangential_rad; }

TEST(PayloadEffects, CableLengthOffsetSetsThePendulumPeriod) {
  CraneModel model = paper_ideal_model();
  model.effects.initial_swing_tangential_rad = deg_to_rad(0.5);
  model.effects.cable_length_offset_m = 0.2;
  const RunLog log = free_swing(model, 20.0);
  const auto up = test::upward_zero_crossings_s(log.samples, tangential);
  ASSERT_GE(up.size(), 5u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  EXPECT_NEAR(period, pendulum_period_s(model.geometry, 1.2), 1e-3 * period);
}

TEST(PayloadEffects, AeroDragDecaysTheAmplitudeAsQuadraticDragShould) {
  // Energy lost per cycle to a drag -k|v|v at small amplitude A: dA = -(8/3) k L A^2.
  CraneModel model = paper_ideal_model();
  const double a0 = deg_to_rad(10.0), k_per_m = 0.05;
  model.effects.initial_swing_radial_rad = a0;
  model.effects.aero_drag_per_m = k_per_m;
  const double period = pendulum_period_s(model.geometry, 1.0);
  const RunLog log = free_swing(model, 1.05 * period);
  double peak_after_one_cycle = 0.0;
  for (const Sample& s : log.samples) {
    if (s.t_s > 0.75 * period) peak_after_one_cycle = std::max(peak_after_one_cycle, s.swing_radial_rad);
  }
  const double expected_loss = 8.0 / 3.0 * k_per_m * 1.0 * a0 * a0;
  EXPECT_NEAR(a0 - peak_after_one_cycle, expected_loss, 0.05 * expected_loss);
}

TEST(SensorEffects, OffsetAndDelayChangeOnlyWhatIsReported) {
  CraneModel model = paper_servo_model();
  SimulationOptions o;
  o.duration_s = 8.0;
  const JointCommands commands = test::paper_table6_servo_commands();
  const RunLog truth = simulate_run(model, commands, test::paper_start(), o);
  model.effects.sensor_offset_tangential_rad = deg_to_rad(0.3);
  model.effects.sensor_offset_radial_rad = deg_to_rad(-0.2);
  model.effects.sensor_delay_s = 0.125;  // 12.5 samples: interpolated
  const RunLog seen = simulate_run(model, commands, test::paper_start(), o);
  for (std::size_t k = 13; k < seen.samples.size(); ++k) {
    const double late_t = 0.5 * (truth.samples[k - 13].swing_tangential_rad +
                                 truth.samples[k - 12].swing_tangential_rad);
    ASSERT_NEAR(seen.samples[k].swing_tangential_rad, late_t + deg_to_rad(0.3), 1e-12) << k;
    ASSERT_DOUBLE_EQ(seen.samples[k].joint[0], truth.samples[k].joint[0]);
  }
  EXPECT_NEAR(seen.samples[5].swing_radial_rad, deg_to_rad(-0.2), 1e-15);
}

// The payload driven by a run's own joint samples swings as in the run: max error / peak swing.
double replay_error_share(const CraneModel& model) {
  SimulationOptions o;
  o.duration_s = 12.0;
  const RunLog run = simulate_run(model, test::paper_table6_servo_commands(), test::paper_start(), o);
  JointPath path;
  path.sample_hz = o.sample_hz;
  for (const Sample& s : run.samples) {
    for (int a = 0; a < kAxisCount; ++a) path.position[a].push_back(s.joint[a]);
  }
  RunLog replayed;
  struct Collect final : SampleSink {
    std::vector<Sample>* out;
    bool on_sample(const Sample& s) override {
      out->push_back(s);
      return true;
    }
  } sink;
  sink.out = &replayed.samples;
  EXPECT_EQ(replay_payload(model, path, sink), SimulationStatus::completed);
  EXPECT_EQ(replayed.samples.size(), run.samples.size());
  double max_swing = 0.0, max_error = 0.0;
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    max_swing = std::max(max_swing, std::abs(run.samples[k].swing_tangential_rad));
    max_error = std::max({max_error,
                          std::abs(replayed.samples[k].swing_tangential_rad -
                                   run.samples[k].swing_tangential_rad),
                          std::abs(replayed.samples[k].swing_radial_rad -
                                   run.samples[k].swing_radial_rad)});
  }
  return max_error / max_swing;
}

TEST(PayloadReplay, MeasuredJointMotionReproducesTheSimulatedSwing) {
  CraneModel model = paper_servo_model();
  model.effects.swing_damping_per_s = 0.05;
  // The spline through 100 Hz joint samples misses only the servo's millisecond transients.
  EXPECT_LT(replay_error_share(model), 0.01);
}

TEST(PayloadReplay, BacklashEngagementIsFeltByThePayloadAsTheJointMovesIt) {
  // The joint's rate stays continuous through the contact, so the swing the simulation predicts
  // is the swing its own joint motion causes (the stages of a diagnosis agree).
  CraneModel model = paper_servo_model();
  model.effects.of(Axis::slew).backlash = deg_to_rad(2.0);
  model.effects.of(Axis::luff).backlash = deg_to_rad(1.0);
  EXPECT_LT(replay_error_share(model), 0.02);
}

}  // namespace
}  // namespace swingfree
