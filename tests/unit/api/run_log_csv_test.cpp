#include "swingfree/api/run_log_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "expect_input_error.hpp"
#include "swingfree/sim/bang_coast_bang.hpp"

namespace swingfree::api {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
const std::string kCommandHeader = "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n";

JointCommands commands_from(const std::string& text) {
  std::istringstream in(text);
  return read_command_csv(in);
}

RunLogColumns run_log_from(const std::string& text) {
  std::istringstream in(text);
  return read_run_log_csv(in);
}

TEST(CommandCsv, TwoRowsAtOneTimeMakeAStep) {
  // A piecewise-constant history: the rate jumps from 1 to 3 deg/s at 0.5 s.
  const JointCommands c = commands_from(kCommandHeader + "0,1,0,0\n0.5,1,0,0\n0.5,3,0,0\n1,3,0,0\n");
  EXPECT_NEAR(c.of(Axis::slew).rate_at(0.25), 1 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(c.of(Axis::slew).rate_at(0.5), 3 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(c.of(Axis::slew).rate_at(0.75), 3 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(c.of(Axis::slew).integral_to(1.0), 2 * kRadPerDeg, 1e-15);
}

TEST(CommandCsv, ColumnsInAnyOrderUnitsAndInterpolation) {
  // Extra columns are ignored; rates in deg/s (slew, luff) and m/s (hoist).
  const JointCommands c = commands_from(
      "note,cmd_hoist_rate,t,cmd_luff_rate,cmd_slew_rate\r\n"
      "1,0.02,0,-3,10\r\n"
      "2,0.04,1,-1,20\r\n"
      "\n");
  EXPECT_NEAR(c.of(Axis::slew).rate_at(0.5), 15 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(c.of(Axis::luff).rate_at(0.25), -2.5 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(c.of(Axis::hoist).rate_at(0.5), 0.03, 1e-15);
  // Zero after the last row; the integral is the trapezoid of the rows.
  EXPECT_EQ(c.of(Axis::slew).rate_at(1.5), 0.0);
  EXPECT_NEAR(c.of(Axis::slew).integral_to(2.0), 15 * kRadPerDeg, 1e-15);
  EXPECT_EQ(c.end_time_s(), 1.0);
}

TEST(CommandCsv, Errors) {
  EXPECT_INPUT_ERROR(commands_from(""), "invalid_csv", "line 1", "empty command file");
  EXPECT_INPUT_ERROR(commands_from("\n  \n"), "invalid_csv", "line 1", "empty command file");
  EXPECT_INPUT_ERROR(commands_from("t,cmd_slew_rate,cmd_hoist_rate\n0,0,0\n"), "missing_field",
                     "line 1", "missing column 'cmd_luff_rate'");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader), "invalid_csv", "line 2", "no data rows");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0,0\n0.1,1,abc,0\n"), "wrong_type",
                     "line 3, column cmd_luff_rate", "expected a number, got 'abc'");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,,0\n"), "wrong_type",
                     "line 2, column cmd_luff_rate", "empty cell");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0,0\n0.1,1,2,0x\n"), "wrong_type",
                     "line 3, column cmd_hoist_rate", "got '0x'");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,NaN,0,0\n"), "not_finite",
                     "line 2, column cmd_slew_rate", "expected a finite number, got 'NaN'");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,inf,0\n"), "not_finite",
                     "line 2, column cmd_luff_rate", "got 'inf'");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0,1e999\n"), "not_finite",
                     "line 2, column cmd_hoist_rate", "out of the range");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0\n"), "invalid_csv", "line 2",
                     "3 cells, expected 4");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0,0,0\n"), "invalid_csv", "line 2",
                     "5 cells, expected 4");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "-0.1,0,0,0\n"), "out_of_range",
                     "line 2, column t", "time must be >= 0 s, got -0.1");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0,0\n0.2,0,0,0\n\n0.2,1,0,0\n0.2,2,0,0\n"),
                     "invalid_csv", "line 6, column t", "a third row at 0.2 s");
  EXPECT_INPUT_ERROR(commands_from(kCommandHeader + "0,0,0,0\n0.2,0,0,0\n0.1,0,0,0\n"),
                     "invalid_csv", "line 4, column t", "time must increase");
  EXPECT_INPUT_ERROR(commands_from("t,cmd_slew_rate,cmd_luff_rate,t,cmd_hoist_rate\n0,0,0,0,0\n"),
                     "invalid_csv", "line 1, column t", "appears twice");
}

TEST(RunLogCsv, HeaderIsExact) {
  std::ostringstream out;
  write_run_log_csv(out, {});
  EXPECT_EQ(out.str(),
            "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,"
            "swing_radial\n");
}

TEST(RunLogCsv, RowInUserUnits) {
  Sample s;
  s.t_s = 1.25;
  s.cmd_rate = {kRadPerDeg * 10, -kRadPerDeg * 5, 0.05};
  s.joint = {kRadPerDeg * 40, kRadPerDeg * 35, 1.2};
  s.swing_tangential_rad = kRadPerDeg * 0.5;
  s.swing_radial_rad = -kRadPerDeg * 1.5;
  std::ostringstream out;
  write_run_log_csv(out, std::span<const Sample>(&s, 1));
  EXPECT_EQ(out.str().substr(out.str().find('\n') + 1), "1.25,10,-5,0.05,40,35,1.2,0.5,-1.5\n");
}

TEST(RunLogCsv, WriteThenReadRoundTrip) {
  // A real run: the paper's test maneuver on the servo model plus a hoist move.
  JointCommands commands;
  commands.of(Axis::slew) = BangCoastBang{1.73, 2.58, 4.66, 40 * kRadPerDeg}.to_rate_profile();
  commands.of(Axis::luff) = BangCoastBang{1.59, 1.28, 3.47, -30 * kRadPerDeg}.to_rate_profile();
  commands.of(Axis::hoist) = BangCoastBang{1.0, 1.0, 3.0, -0.2}.to_rate_profile();
  const RunLog run = simulate_run(paper_servo_model(), commands,
                                  StartConfiguration{0.0, 65 * kRadPerDeg, 1.0},
                                  SimulationOptions{6.0, 100.0});
  std::stringstream csv;
  write_run_log_csv(csv, run.samples);
  const RunLogColumns back = read_run_log_csv(csv);
  ASSERT_EQ(back.t_s.size(), run.samples.size());
  // Nine significant digits in user units.
  const auto near = [](double a, double b, double unit) {
    return std::abs(a - b) <= 1e-8 * std::max(std::abs(b), unit);
  };
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const Sample& s = run.samples[k];
    EXPECT_TRUE(near(back.t_s[k], s.t_s, 1.0)) << k;
    for (int a = 0; a < kAxisCount; ++a) {
      EXPECT_TRUE(near(back.cmd_rate[a][k], s.cmd_rate[a], kRadPerDeg)) << k << " axis " << a;
      EXPECT_TRUE(near(back.joint[a][k], s.joint[a], kRadPerDeg)) << k << " axis " << a;
    }
    EXPECT_TRUE(near(back.swing_tangential_rad[k], s.swing_tangential_rad, kRadPerDeg)) << k;
    EXPECT_TRUE(near(back.swing_radial_rad[k], s.swing_radial_rad, kRadPerDeg)) << k;
  }
  // The same text read as a command file gives back the commanded rates.
  csv.clear();
  csv.seekg(0);
  const JointCommands cmd = read_command_csv(csv);
  EXPECT_NEAR(cmd.of(Axis::slew).rate_at(2.0), commands.of(Axis::slew).rate_at(2.0), 1e-9);
  EXPECT_NEAR(cmd.of(Axis::hoist).rate_at(0.5), commands.of(Axis::hoist).rate_at(0.5), 1e-9);
}

TEST(RunLogCsv, ReaderNeedsAllNineColumns) {
  EXPECT_INPUT_ERROR(run_log_from(kCommandHeader + "0,0,0,0\n"), "missing_field", "line 1",
                     "missing column 'slew'");
}

TEST(CommandCsv, WriterMatchesTheRunLogColumns) {
  const std::vector<double> t = {0.0, 0.5}, slew = {0.0, kRadPerDeg * 2}, luff = {0.0, 0.0},
                            hoist = {0.0, -0.01};
  std::stringstream out;
  write_command_csv(out, t, slew, luff, hoist);
  EXPECT_EQ(out.str(), kCommandHeader + "0,0,0,0\n0.5,2,0,-0.01\n");
  EXPECT_NEAR(read_command_csv(out).of(Axis::slew).rate_at(0.25), kRadPerDeg, 1e-15);
}

}  // namespace
}  // namespace swingfree::api
