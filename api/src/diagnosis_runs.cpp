#include "swingfree/api/diagnosis_runs.hpp"

#include <cmath>

#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"

namespace swingfree::api {

namespace {
// Sampling jitter tolerated in a log, as a fraction of its sample interval.
constexpr double kIntervalTolerance = 0.01;
// The first data row of a run log is its second line (the header is the first).
std::string row_path(std::size_t row) {
  return "line " + std::to_string(row + 2) + ", column t";
}
}  // namespace

MeasuredRun measured_run_from_log(const RunLogColumns& log, const std::string& name) {
  const std::size_t n = log.t_s.size();
  if (n < 3) {
    throw InputError(error_code::invalid_csv,
                     "a run needs at least 3 rows, got " + std::to_string(n), "");
  }
  const double dt = log.t_s[1] - log.t_s[0];
  for (std::size_t k = 2; k < n; ++k) {
    const double step = log.t_s[k] - log.t_s[k - 1];
    if (std::abs(step - dt) > kIntervalTolerance * dt) {
      throw InputError(error_code::invalid_csv,
                       "sample interval " + detail::format_number(step) +
                           " s differs from the run's first interval " +
                           detail::format_number(dt) + " s: a run must be sampled uniformly",
                       row_path(k));
    }
  }
  MeasuredRun run;
  run.name = name;
  run.sample_hz = (n - 1) / (log.t_s.back() - log.t_s.front());
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = k / run.sample_hz;
  for (int a = 0; a < kAxisCount; ++a) {
    run.commands.axis[a] = RateProfile(t, log.cmd_rate[a]);
    run.joint[a] = log.joint[a];
  }
  run.start = {log.joint[0][0], log.joint[1][0], log.joint[2][0]};
  run.swing_tangential_rad = log.swing_tangential_rad;
  run.swing_radial_rad = log.swing_radial_rad;
  return run;
}

MeasuredRun read_measured_run(std::istream& in, const std::string& name) {
  return measured_run_from_log(read_run_log_csv(in), name);
}

void check_diagnosis_input(const std::vector<MeasuredRun>& runs, const DiagnosisOptions& options) {
  const std::vector<RequestIssue> issues = validate_diagnosis(runs, options);
  if (!issues.empty()) {
    throw InputError(error_code::invalid_value, issues.front().message, issues.front().field);
  }
}

}  // namespace swingfree::api
