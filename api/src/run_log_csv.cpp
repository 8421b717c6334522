#include "swingfree/api/run_log_csv.hpp"

#include <cstdio>

#include "csv_table.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::api {

namespace {

// User unit per core unit of each run-log column.
constexpr double kDegPerRad = rad_to_deg(1.0);
constexpr std::array<double, 9> kUserPerCore = {1.0,        kDegPerRad, kDegPerRad,
                                                1.0,        kDegPerRad, kDegPerRad,
                                                1.0,        kDegPerRad, kDegPerRad};

void write_header(std::ostream& out, std::size_t column_count) {
  for (std::size_t c = 0; c < column_count; ++c) {
    if (c > 0) out << ',';
    out << kRunLogColumns[c];
  }
  out << '\n';
}

// One row of core-unit values, converted to the user units of the leading run-log columns.
void write_row(std::ostream& out, std::span<const double> core_values) {
  char buf[32];
  for (std::size_t c = 0; c < core_values.size(); ++c) {
    std::snprintf(buf, sizeof buf, "%.9g", core_values[c] * kUserPerCore[c]);
    if (c > 0) out << ',';
    out << buf;
  }
  out << '\n';
}

std::vector<double> to_core(std::vector<double> user_values, std::size_t column) {
  for (double& v : user_values) v /= kUserPerCore[column];
  return user_values;
}

}  // namespace

void write_run_log_csv(std::ostream& out, std::span<const Sample> samples) {
  write_header(out, kRunLogColumns.size());
  for (const Sample& s : samples) {
    const std::array<double, 9> row = {s.t_s,      s.cmd_rate[0], s.cmd_rate[1],
                                       s.cmd_rate[2], s.joint[0],  s.joint[1],
                                       s.joint[2],    s.swing_tangential_rad, s.swing_radial_rad};
    write_row(out, row);
  }
}

void write_command_csv(std::ostream& out, std::span<const double> t_s,
                       std::span<const double> slew_rate, std::span<const double> luff_rate,
                       std::span<const double> hoist_rate) {
  write_header(out, 4);
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    const std::array<double, 4> row = {t_s[k], slew_rate[k], luff_rate[k], hoist_rate[k]};
    write_row(out, row);
  }
}

JointCommands read_command_csv(std::istream& in) {
  const std::span<const std::string_view> columns(kRunLogColumns.data(), 4);
  std::vector<std::vector<double>> values = detail::read_timed_csv(in, columns, "command file", true);
  JointCommands commands;
  for (int a = 0; a < kAxisCount; ++a) {
    commands.axis[a] = RateProfile(values[0], to_core(std::move(values[1 + a]), 1 + a));
  }
  return commands;
}

RunLogColumns read_run_log_csv(std::istream& in) {
  std::vector<std::vector<double>> v = detail::read_timed_csv(in, kRunLogColumns, "run log");
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = to_core(std::move(v[c]), c);
  RunLogColumns log;
  log.t_s = std::move(v[0]);
  for (int a = 0; a < kAxisCount; ++a) {
    log.cmd_rate[a] = std::move(v[1 + a]);
    log.joint[a] = std::move(v[4 + a]);
  }
  log.swing_tangential_rad = std::move(v[7]);
  log.swing_radial_rad = std::move(v[8]);
  return log;
}

}  // namespace swingfree::api
