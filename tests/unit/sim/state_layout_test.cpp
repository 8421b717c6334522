// The simulator integrates a compact state when no axis has a drive-chain effect and the full
// state otherwise, by the same arithmetic (docs/physics.md, "Integration"): both must give the
// same bits. A rate limit makes an axis' drive chain non-default, so the run takes the full
// state; a limit of the largest double is never reached, and the full state's extra steps are
// then exact (a zero bias added, a gear scale of 1, no lag, no backlash), so its run must be the
// compact run's bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>

#include "sim_test_support.hpp"

namespace swingfree {
namespace {

// Every field of a sample, as bits.
std::vector<std::uint64_t> sample_bits(const Sample& s) {
  std::vector<std::uint64_t> bits = {std::bit_cast<std::uint64_t>(s.t_s),
                                     std::bit_cast<std::uint64_t>(s.swing_tangential_rad),
                                     std::bit_cast<std::uint64_t>(s.swing_radial_rad)};
  for (int a = 0; a < kAxisCount; ++a) {
    for (double v : {s.cmd_rate[a], s.joint[a], s.joint_rate[a]}) {
      bits.push_back(std::bit_cast<std::uint64_t>(v));
    }
  }
  return bits;
}

// Slew, luff and hoist moving together, with payload and sensor effects and a transport delay
// (which both layouts apply).
CraneModel loaded_model(CraneModel m) {
  m.geometry.pivot_offset_m = 0.3;
  m.effects.wind_x_mps2 = 0.3;
  m.effects.swing_damping_per_s = 0.1;
  m.effects.aero_drag_per_m = 0.5;
  m.effects.initial_swing_tangential_rad = deg_to_rad(2.0);
  m.effects.sensor_offset_radial_rad = deg_to_rad(0.5);
  m.effects.sensor_delay_s = 0.03;
  m.effects.of(Axis::luff).transport_delay_s = 0.12;
  return m;
}

RunLog run(const CraneModel& model) {
  const JointCommands commands = test::bcb_commands(BangCoastBang{1.2, 1.5, 3.5, deg_to_rad(60.0)},
                                                   BangCoastBang{1.0, 0.8, 3.0, deg_to_rad(20.0)},
                                                   BangCoastBang{0.7, 0.9, 2.5, 0.2});
  SimulationOptions options;
  options.duration_s = 8.0;
  return simulate_run(model, commands, {deg_to_rad(-10.0), deg_to_rad(50.0), 1.1}, options);
}

TEST(StateLayout, FullStateWithNeutralDriveChainGivesTheCompactRunsBits) {
  for (const CraneModel& base : {paper_servo_model(), paper_ideal_model()}) {
    const CraneModel compact = loaded_model(base);
    for (int axis = 0; axis < kAxisCount; ++axis) {
      CraneModel full = compact;
      full.effects.axis[axis].rate_max = std::numeric_limits<double>::max();
      const RunLog a = run(compact), b = run(full);
      ASSERT_EQ(a.status, SimulationStatus::completed);
      ASSERT_EQ(a.samples.size(), b.samples.size());
      std::size_t differing = 0;
      for (std::size_t k = 0; k < a.samples.size(); ++k) {
        differing += sample_bits(a.samples[k]) != sample_bits(b.samples[k]);
      }
      EXPECT_EQ(differing, 0u) << "axis " << axis << ", of " << a.samples.size() << " samples";

      // The full state is the one that applies limits: a limit below the axis' commanded peak
      // (slew 27.9 deg/s, luff 9.5 deg/s, hoist 0.12 m/s) changes the run.
      CraneModel biting = compact;
      biting.effects.axis[axis].rate_max = axis == 2 ? 0.01 : deg_to_rad(5.0);
      const RunLog c = run(biting);
      EXPECT_NE(sample_bits(c.samples.back()), sample_bits(a.samples.back())) << "axis " << axis;
    }
  }
}

}  // namespace
}  // namespace swingfree
