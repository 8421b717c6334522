// The stepper against the one-shot simulation: a run driven chunk by chunk with held rates must
// give the bits of simulate() on the same piecewise-constant command history, for every model
// layout (servos, ideal actuators, drive-chain effects, transport and sensor delays).
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <vector>

#include "sim_test_support.hpp"
#include "swingfree/sim/simulation_stepper.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

struct Chunk {
  std::size_t n_samples;
  std::array<double, kAxisCount> rate;
};

// Uneven chunks of changing rates, some a single sample long; one at three times the slew's
// saturated speed, as a drain spike goes (the servos' finer sub-steps after its steep edges span
// the chunks).
std::vector<Chunk> driving() {
  const double d = deg_to_rad(1.0);
  return {{10, {4 * d, 0, 0}},       {1, {4 * d, -2 * d, 0.02}}, {37, {6 * d, -3 * d, 0.05}},
          {5, {0, -3 * d, 0}},       {2, {-40 * d, 0, 0}},       {1, {0, 0, 0}},
          {1, {0, 0, 0}},            {1, {0, 0, 0}},             {50, {-2 * d, 0, -0.04}},
          {3, {0, 0, 0}},            {100, {1 * d, 2 * d, 0}},   {20, {0, 0, 0}}};
}

using test::CollectSamples;
using test::expect_same_bits;

// The same history as knots, two per chunk (what a command CSV with a row at each end says).
JointCommands as_commands(const std::vector<Chunk>& chunks, double sample_hz) {
  JointCommands out;
  for (int a = 0; a < kAxisCount; ++a) {
    std::vector<double> t, rate;
    std::size_t k = 0;
    for (const Chunk& c : chunks) {
      t.push_back(static_cast<double>(k) / sample_hz);
      k += c.n_samples;
      t.push_back(static_cast<double>(k) / sample_hz);
      rate.push_back(c.rate[a]);
      rate.push_back(c.rate[a]);
    }
    out.axis[a] = RateProfile(t, rate);
  }
  return out;
}

void expect_chunks_equal_one_shot(const CraneModel& model, double sample_hz) {
  const std::vector<Chunk> chunks = driving();
  SimulationStepper stepper(model, test::paper_start(), sample_hz);
  CollectSamples chunked;
  for (const Chunk& c : chunks) {
    ASSERT_EQ(stepper.advance(c.rate, c.n_samples, chunked), SimulationStatus::completed);
  }
  SimulationOptions o;
  o.sample_hz = sample_hz;
  o.duration_s = stepper.t_s();
  const RunLog one_shot = simulate_run(model, as_commands(chunks, sample_hz), test::paper_start(), o);
  ASSERT_EQ(one_shot.status, SimulationStatus::completed);
  ASSERT_EQ(chunked.samples.size() + 1, one_shot.samples.size());
  for (std::size_t i = 0; i < chunked.samples.size(); ++i) {
    expect_same_bits(chunked.samples[i], one_shot.samples[i]);
  }
  // The reached state, before any later command is known, is the one-shot run's last sample
  // (whose commands have ended too); with a sensor delay only the reported swing differs.
  const Sample end = stepper.current();
  const Sample& last = one_shot.samples.back();
  for (int i = 0; i < kAxisCount; ++i) EXPECT_EQ(end.joint[i], last.joint[i]);
  if (model.effects.sensor_delay_s == 0.0 && model.effects.sensor_offset_radial_rad == 0.0) {
    EXPECT_EQ(end.swing_tangential_rad, last.swing_tangential_rad);
    EXPECT_EQ(end.swing_radial_rad, last.swing_radial_rad);
  }
}

TEST(SimulationStepper, ServoCraneInChunksIsTheOneShotRun) {
  expect_chunks_equal_one_shot(paper_servo_model(), 100.0);
}

TEST(SimulationStepper, IdealActuatorsInChunksAreTheOneShotRun) {
  expect_chunks_equal_one_shot(paper_ideal_model(), 50.0);
}

TEST(SimulationStepper, DriveChainEffectsAndDelaysInChunksAreTheOneShotRun) {
  CraneModel model = paper_servo_model();
  AxisEffects& slew = model.effects.of(Axis::slew);
  slew.lag_s = 0.05;
  slew.backlash = deg_to_rad(0.2);
  slew.transport_delay_s = 0.137;  // longer than several chunks
  model.effects.of(Axis::luff).deadband = deg_to_rad(0.5);
  model.effects.of(Axis::hoist).transport_delay_s = 0.02;
  model.effects.sensor_delay_s = 0.045;
  model.effects.sensor_offset_radial_rad = deg_to_rad(0.1);
  expect_chunks_equal_one_shot(model, 100.0);
}

TEST(SimulationStepper, TheCraneMovesFromWhereItWas) {
  SimulationStepper stepper(paper_ideal_model(), test::paper_start(), 100.0);
  CollectSamples sink;
  const double rate = deg_to_rad(5.0);
  stepper.advance({rate, 0.0, 0.0}, 100, sink);  // 1 s at 5 deg/s
  stepper.advance({0.0, 0.0, 0.0}, 50, sink);
  EXPECT_NEAR(stepper.current().joint[0], test::paper_start().slew_rad + rate, 1e-12);
  EXPECT_EQ(sink.samples.size(), 150u);
  EXPECT_DOUBLE_EQ(stepper.t_s(), 1.5);
}

}  // namespace
}  // namespace swingfree
