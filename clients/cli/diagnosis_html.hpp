// The HTML report of `swingfree diagnose`: the localization heat map of the nominal and calibrated
// models; the candidate ranking; a held-out run's measured, nominal and calibrated signals of
// every channel (the calibrated model of its split, fitted without it) with their RMS errors;
// per run, the same signals against the model fitted on every run (inline SVG plots). A single
// self-contained file.
#pragma once

#include <ostream>
#include <vector>

#include "swingfree/diagnose/diagnosis.hpp"

namespace swingfree::cli {

void write_diagnosis_html(std::ostream& out, const DiagnosisReport& report,
                          const std::vector<MeasuredRun>& runs, const CraneModel& nominal);

}  // namespace swingfree::cli
