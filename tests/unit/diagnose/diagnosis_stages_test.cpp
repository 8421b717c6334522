// Stage separation and localization: command phases, and that each stage's effect lands in its
// own stage, channel and phase.
#include <gtest/gtest.h>

#include "swingfree/diagnose/diagnosis_stages.hpp"
#include "swingfree/sim/units.hpp"
#include "synthetic_runs.hpp"

namespace swingfree {
namespace {

TEST(CommandPhases, FollowABangCoastBangProfile) {
  // Rate ramps up over [0, 1], holds to 3, ramps down to 4: then nothing.
  const RateProfile p({0.0, 1.0, 3.0, 4.0}, {0.0, 0.2, 0.2, 0.0});
  const std::vector<Phase> ph = command_phases(p, 4.0, 10.0, 50);
  EXPECT_EQ(ph[5], Phase::accelerate);
  EXPECT_EQ(ph[20], Phase::coast);
  EXPECT_EQ(ph[35], Phase::decelerate);
  EXPECT_EQ(ph[40], Phase::residual);
  EXPECT_EQ(ph[49], Phase::residual);
  // A negative move: |rate| grows while the rate falls.
  const RateProfile n({0.0, 1.0, 2.0}, {0.0, -0.2, 0.0});
  const std::vector<Phase> pn = command_phases(n, 2.0, 10.0, 25);
  EXPECT_EQ(pn[5], Phase::accelerate);
  EXPECT_EQ(pn[15], Phase::decelerate);
}

TEST(PrimaryAxis, IsTheAxisWhoseCommandEndsLast) {
  JointCommands c;
  c.of(Axis::slew) = RateProfile({0.0, 1.0, 2.0}, {0.0, 0.1, 0.0});
  c.of(Axis::luff) = RateProfile({0.0, 1.5, 3.0}, {0.0, 0.1, 0.0});
  EXPECT_EQ(primary_axis(c), Axis::luff);
}

struct StageCase {
  const char* name;
  Stage stage;
  Channel channel;
  void (*apply)(CraneModel&);
};

class Localization : public ::testing::TestWithParam<StageCase> {};

TEST_P(Localization, PutsTheGapInTheStageAndChannelOfTheEffect) {
  const StageCase& c = GetParam();
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  c.apply(truth);
  testing::SyntheticSpec spec;
  spec.runs = 3;
  spec.seed = 11;
  const auto runs = testing::synthetic_runs(truth, spec);
  const StageAnalysis a = analyze_stages(nominal, runs);
  ASSERT_TRUE(a.completed);
  EXPECT_EQ(a.where().stage, c.stage) << stage_name(a.where().stage);
  EXPECT_GT(a.stage_share(c.stage), 0.6);
  EXPECT_EQ(a.where().channel, c.channel) << channel_name(a.where().channel);
  double total = 0.0;
  for (const GapCell& cell : a.cells) total += cell.share;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

// The expected channels. Actuator effects: the joint they act on. The runs slew 25-45 deg and
// luff 6-15 deg, so the largest swing, and what damping, a longer cable or a late sensor change
// most, is the slew's tangential one. A wind along world x tilts the rest direction by
// atan(0.4 / 9.81) = 2.3 deg towards +x, in the slewing frame 2.3 deg cos(slew) radially and
// -2.3 deg sin(slew) tangentially: these runs stay within slew -34..11 deg (rms of cos 0.96, of
// sin 0.29), so the radial channel. A radial sensor offset shows on the radial channel only.
INSTANTIATE_TEST_SUITE_P(
    Effects, Localization,
    ::testing::Values(
        StageCase{"luff_delay", Stage::actuator, Channel::luff,
                  [](CraneModel& m) { m.effects.of(Axis::luff).transport_delay_s = 0.25; }},
        StageCase{"slew_saturation", Stage::actuator, Channel::slew,
                  [](CraneModel& m) {
                    m.actuators.of(Axis::slew).v_max_V = 6.0;
                    m.actuators.of(Axis::slew).v_min_V = -6.0;
                  }},
        StageCase{"damping", Stage::payload, Channel::swing_tangential,
                  [](CraneModel& m) { m.effects.swing_damping_per_s = 0.3; }},
        StageCase{"wind", Stage::payload, Channel::swing_radial,
                  [](CraneModel& m) { m.effects.wind_x_mps2 = 0.4; }},
        StageCase{"cable", Stage::payload, Channel::swing_tangential,
                  [](CraneModel& m) { m.effects.cable_length_offset_m = 0.15; }},
        StageCase{"offset", Stage::sensor, Channel::swing_radial,
                  [](CraneModel& m) { m.effects.sensor_offset_radial_rad = deg_to_rad(1.0); }},
        StageCase{"delay", Stage::sensor, Channel::swing_tangential,
                  [](CraneModel& m) { m.effects.sensor_delay_s = 0.2; }}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Localization, OfTheTrueModelHasNoGapAboveTheNoise) {
  const CraneModel model = paper_servo_model();
  testing::SyntheticSpec spec;
  spec.runs = 2;
  const auto runs = testing::synthetic_runs(model, spec);
  const StageAnalysis a = analyze_stages(model, runs);
  // Above the sensor noise and the logger's late reading of the swing, only what differentiating
  // quantized joints twice (payload stage) leaves.
  const testing::LoggerFloor floor = testing::logger_floor(runs, spec.sensor);
  for (int c = 0; c < 2; ++c) {
    EXPECT_LT(a.figures.full_swing_rms_rad[c], 1.25 * floor.channel_rad[c]);
    EXPECT_LT(a.figures.payload_swing_rms_rad[c], 1.5 * floor.channel_rad[c]);
  }
  EXPECT_LT(rad_to_deg(a.figures.joint_rms[0]), 0.01);
}

}  // namespace
}  // namespace swingfree
