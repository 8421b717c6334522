// The independent engine against the core's simulator where both model the same physics: they
// share no code, so their agreement checks both.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "independent_crane/fly.hpp"
#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace independent_crane {
namespace {

using swingfree::Axis;
using swingfree::BangCoastBang;
using swingfree::CraneModel;
using swingfree::deg_to_rad;
using swingfree::JointCommands;
using swingfree::MeasuredRun;
using swingfree::rad_to_deg;
using swingfree::StartConfiguration;

// Slew 35 deg in 3.2 s, luff -12 deg in 2.8 s, cable -0.15 m in 2.5 s (which saturates the
// hoist servo, 0.06 m/s out but 0.1 m/s commanded), all from rest.
JointCommands three_axis_commands() {
  JointCommands c;
  c.of(Axis::slew) = BangCoastBang{0.9, 1.1, 3.2, deg_to_rad(35.0)}.to_rate_profile();
  c.of(Axis::luff) = BangCoastBang{0.8, 0.8, 2.8, deg_to_rad(-12.0)}.to_rate_profile();
  c.of(Axis::hoist) = BangCoastBang{0.6, 0.6, 2.5, -0.15}.to_rate_profile();
  return c;
}
const StartConfiguration kStart{deg_to_rad(-10.0), deg_to_rad(50.0), 1.1};
constexpr double kDuration_s = 10.0;

// Largest difference between the engine's exact log and the core's samples: swing (deg) and
// joints (deg for slew and luff, m for the cable).
struct Difference {
  double swing_deg{0.0}, joint_deg{0.0}, cable_m{0.0}, swing_peak_deg{0.0};
};
Difference against_core(const CraneModel& model, double core_step_s = 0.0005) {
  const JointCommands commands = three_axis_commands();
  const MeasuredRun run = fly(Crane{model}, commands, kStart, kDuration_s, SensorModel::exact());
  swingfree::SimulationOptions options;
  options.duration_s = kDuration_s;
  options.max_step_s = core_step_s;
  const swingfree::RunLog log = swingfree::simulate_run(model, commands, kStart, options);
  EXPECT_EQ(log.samples.size(), run.size());
  Difference d;
  for (std::size_t k = 0; k < std::min(run.size(), log.samples.size()); ++k) {
    const swingfree::Sample& s = log.samples[k];
    d.swing_deg = std::max({d.swing_deg, rad_to_deg(std::abs(s.swing_tangential_rad - run.swing_tangential_rad[k])),
                            rad_to_deg(std::abs(s.swing_radial_rad - run.swing_radial_rad[k]))});
    d.joint_deg = std::max({d.joint_deg, rad_to_deg(std::abs(s.joint[0] - run.joint[0][k])),
                            rad_to_deg(std::abs(s.joint[1] - run.joint[1][k]))});
    d.cable_m = std::max(d.cable_m, std::abs(s.joint[2] - run.joint[2][k]));
    d.swing_peak_deg = std::max(d.swing_peak_deg, rad_to_deg(std::abs(s.swing_tangential_rad)));
  }
  return d;
}

TEST(IndependentCrane, AgreesWithTheCoreOnTheServoCraneWithPayloadAndSensorEffects) {
  CraneModel model = swingfree::paper_servo_model();
  model.geometry.pivot_offset_m = 0.3;
  model.effects.wind_x_mps2 = 0.3;
  model.effects.swing_damping_per_s = 0.1;
  model.effects.aero_drag_per_m = 0.5;
  model.effects.cable_length_offset_m = 0.1;
  model.effects.sensor_offset_tangential_rad = deg_to_rad(0.7);
  model.effects.sensor_offset_radial_rad = deg_to_rad(-0.4);
  model.effects.sensor_delay_s = 0.137;
  const Difference d = against_core(model);
  std::printf("servo crane: swing peak %.2f deg, differences swing %.2e deg, joints %.2e deg, "
              "cable %.2e m\n", d.swing_peak_deg, d.swing_deg, d.joint_deg, d.cable_m);
  EXPECT_GT(d.swing_peak_deg, 2.0);
  // The core's late sensor interpolates linearly between its 10 ms samples, the engine reads its
  // dense output: at most peak swing x (g/L) x dt^2 / 8 = 6 deg x 8.2 / s^2 x 1e-4 s^2 / 8
  // = 6e-4 deg apart. Otherwise two integrators (RK4 on knots at 0.5 ms, RK 3/8 across knots at
  // 0.8 ms) of one ODE.
  EXPECT_LT(d.swing_deg, 1e-3);
  EXPECT_LT(d.joint_deg, 1e-3);
  EXPECT_LT(d.cable_m, 1e-5);
}

TEST(IndependentCrane, AgreesWithTheCoreOnTheDriveChainEffectsTheyDefineAlike) {
  // Ideal actuators with delay, dead-band, bias, rate limit, lag and scale on every axis.
  CraneModel model = swingfree::paper_ideal_model();
  for (int a = 0; a < 3; ++a) {
    swingfree::AxisEffects& e = model.effects.axis[a];
    const double unit = a == 2 ? 0.01 : deg_to_rad(1.0);  // a deg/s or a cm/s
    e.transport_delay_s = 0.12;
    e.deadband = 0.5 * unit;
    e.rate_bias = 0.2 * unit;
    e.rate_max = 9.0 * unit;
    e.rate_min = -9.0 * unit;
    e.lag_s = 0.15;
    e.scale = 1.04;
  }
  // The dead-band edges and the rate limit put kinks into the joint rate where neither engine has
  // a step boundary; the core's error there falls with its step (4e-3 deg at its default 2.5 ms,
  // 1e-4 deg at 0.1 ms), so it runs at 0.02 ms and what remains is the engine's own.
  const Difference d = against_core(model, 0.00002);
  std::printf("drive chain: differences swing %.2e deg, joints %.2e deg, cable %.2e m\n",
              d.swing_deg, d.joint_deg, d.cable_m);
  EXPECT_LT(d.swing_deg, 2e-4);
  EXPECT_LT(d.joint_deg, 1e-3);
  EXPECT_LT(d.cable_m, 1e-5);
}

}  // namespace
}  // namespace independent_crane
