// The score of a live session against a target end configuration, and the same figures of a
// maneuver from the service (the optimal one for the session's start and that end). Both are
// measured by the plan metrics that min_time uses (MetricsSink): settle time (swing and every
// joint within tolerance from then on), residual swing after the commands end, joint error.
#pragma once

#include <nlohmann/json.hpp>

#include "swingfree/server/session.hpp"
#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::server {

struct ScoreTolerances {
  double residual_pct;   // residual swing, % of the larger swing peak
  double position_rad;   // slew and luff
  double cable_m;        // hoist
};

// The tolerances of a canonical maneuver request (its options), the optimizer's defaults where
// the request has none.
ScoreTolerances score_tolerances(const nlohmann::json& canonical_request);

// The trainee's figures: the session's history so far, its maneuver ending with the last
// non-zero command and its window with the history. The caller holds the session's lock.
nlohmann::json session_figures(const Session& session, const StartConfiguration& end,
                               const ScoreTolerances& tolerances);

// A maneuver result's commands flown from start on model over its own residual window.
nlohmann::json maneuver_figures(const CraneModel& model, const StartConfiguration& start,
                                const StartConfiguration& end, const nlohmann::json& result,
                                const ScoreTolerances& tolerances, double sample_hz);

}  // namespace swingfree::server
