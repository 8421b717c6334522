// The optimizer's result as JSON (format: docs/cli.md, "Result JSON"), in user units: the
// canonical request, per-axis bang-coast-bang parameters, the duration, metrics on the
// optimization model and on the servo model, the robust worst case, the command history and
// solver info. Every number is finite: a quantity that does not exist (a settle time that never
// came) is null.
#pragma once

#include <nlohmann/json.hpp>

#include "swingfree/plan/metrics.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree::api {

// Metrics of one flown maneuver: residual cost Γ (deg·s), residual fractions (%), residual
// amplitudes and peak swings (deg), final and held joint errors (deg, deg, m), peak commanded
// and measured rates (deg/s, m/s), saturation per axis, settle time (s or null).
nlohmann::json maneuver_metrics_to_json(const ManeuverMetrics& metrics);

// The whole result; `request` is the request that was optimized (written canonically).
nlohmann::json maneuver_result_to_json(const ManeuverRequest& request,
                                       const ManeuverResult& result);

}  // namespace swingfree::api
