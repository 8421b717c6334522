// Run-log CSV (docs/conventions.md, docs/cli.md): one row per sample with the columns
//   t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,swing_radial
// in s, deg/s, deg/s, m/s, deg, deg, m, deg, deg. A command file is the first four columns;
// commanded rates are linearly interpolated between rows and zero after the last.
#pragma once

#include <array>
#include <istream>
#include <ostream>
#include <span>
#include <string_view>
#include <vector>

#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::api {

// The run-log header, in order.
inline constexpr std::array<std::string_view, 9> kRunLogColumns = {
    "t",    "cmd_slew_rate", "cmd_luff_rate", "cmd_hoist_rate",   "slew",
    "luff", "hoist",         "swing_tangential", "swing_radial"};

// Writes the header and one row per sample in user units, 9 significant digits.
void write_run_log_csv(std::ostream& out, std::span<const Sample> samples);

// Writes a command file (the first four run-log columns) from core-unit rates: slew and luff in
// rad/s, hoist in m/s. All spans have the length of t_s.
void write_command_csv(std::ostream& out, std::span<const double> t_s,
                       std::span<const double> slew_rate, std::span<const double> luff_rate,
                       std::span<const double> hoist_rate);

// Reads joint commands from a CSV with a header holding at least t and the three cmd_ columns, in
// any order; other columns (e.g. those of a full run log) are ignored. Rows need non-negative,
// strictly increasing t. Throws InputError naming the line and column.
JointCommands read_command_csv(std::istream& in);

// All nine columns of a run log (measured or simulated), converted to core units.
struct RunLogColumns {
  std::vector<double> t_s;
  std::array<std::vector<double>, kAxisCount> cmd_rate;  // rad/s (slew, luff), m/s (hoist)
  std::array<std::vector<double>, kAxisCount> joint;     // rad (slew, luff), m (hoist)
  std::vector<double> swing_tangential_rad;
  std::vector<double> swing_radial_rad;
};

// Reads a full run log: every column of kRunLogColumns required (any order, extra columns
// ignored), same row rules as read_command_csv. Throws InputError naming the line and column.
RunLogColumns read_run_log_csv(std::istream& in);

}  // namespace swingfree::api
