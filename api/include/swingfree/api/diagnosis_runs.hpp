// Measured runs for the diagnosis from run-log CSVs (run_log_csv.hpp): the commands from the cmd
// columns, the start from the first row, the measured joints and swing, on the run's own uniform
// sample grid (time shifted so the first row is t = 0). Runs may differ in length and sample
// rate: each is simulated on its own grid.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/diagnose/diagnosis.hpp"

namespace swingfree::api {

// A run from the columns of its log. Throws InputError (path "line N, column t") when the rows
// are not uniformly sampled (every interval within 1 % of the first), and (path "") when the log
// has fewer than 3 rows.
MeasuredRun measured_run_from_log(const RunLogColumns& log, const std::string& name);

// Reads a run log (read_run_log_csv) into a measured run named `name`.
MeasuredRun read_measured_run(std::istream& in, const std::string& name);

// Throws InputError (code invalid_value, path the field) for the first problem
// validate_diagnosis finds, naming the run.
void check_diagnosis_input(const std::vector<MeasuredRun>& runs, const DiagnosisOptions& options);

}  // namespace swingfree::api
