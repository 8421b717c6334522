// The HTML report of `swingfree diagnose`: per run, the measured, nominal and calibrated signals
// of every channel (inline SVG plots); the localization heat map of the nominal and calibrated
// models; the candidate ranking. A single self-contained file.
#pragma once

#include <ostream>
#include <vector>

#include "swingfree/diagnose/diagnosis.hpp"

namespace swingfree::cli {

void write_diagnosis_html(std::ostream& out, const DiagnosisReport& report,
                          const std::vector<MeasuredRun>& runs, const CraneModel& nominal);

}  // namespace swingfree::cli
