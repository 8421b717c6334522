// The diagnosis report on the wire (docs/diagnosis.md): report.json and the one-paragraph human
// summary, in user units (deg, deg/s, m, V, s). Parameter keys carry their unit, e.g.
// "v_max_V", "rate_max_deg_s", "backlash_deg", "cable_length_offset_m", "wind_x_mps2".
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swingfree/diagnose/diagnosis.hpp"

namespace swingfree::api {

// The report: where, localization, candidates (best first), verdict, remainder (localization of
// the calibrated model), figures per stage and channel, held-out runs, noise, and the runs'
// names. `runs` are the diagnosed runs, in the order given to diagnose.
nlohmann::json diagnosis_report_json(const DiagnosisReport& report,
                                     const std::vector<MeasuredRun>& runs);

// A candidate's fitted parameters keyed by name and unit, in user units.
nlohmann::json effect_params_json(const EffectCandidate& candidate,
                                  const std::vector<double>& values);

// "gap lies in the slew actuator during coast (71 %); cause: speed_saturation (slew v_max ≈
// 7.5 V); held-out swing error 0.73° → 0.02° (−97 %)", or the statement that there is no
// significant gap, or that no library effect explains it and where the remainder lies.
std::string diagnosis_summary(const DiagnosisReport& report);

}  // namespace swingfree::api
