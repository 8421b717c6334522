#include "swingfree/server/session_score.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "swingfree/api/maneuver_result_json.hpp"
#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/plan/maneuver.hpp"
#include "swingfree/plan/metrics.hpp"
#include "swingfree/server/commands_csv.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::server {

namespace {

using nlohmann::json;

// The maneuver result's metrics format, with the span they were measured over.
json figures_json(const ManeuverMetrics& m, double command_end_s, double window_end_s) {
  json figures = api::maneuver_metrics_to_json(m);
  figures["command_end_s"] = command_end_s;
  figures["window_end_s"] = window_end_s;
  return figures;
}

MetricsSpec spec_of(const CraneModel& model, double command_end_s, const StartConfiguration& end,
                    const ScoreTolerances& tol) {
  return make_metrics_spec(model, command_end_s, end, tol.residual_pct, tol.position_rad,
                           tol.cable_m);
}

}  // namespace

ScoreTolerances score_tolerances(const json& canonical) {
  const ManeuverRequest defaults;
  ScoreTolerances t{defaults.residual_tolerance_pct, defaults.position_tolerance_rad,
                    defaults.cable_tolerance_m};
  const json options = canonical.value("options", json::object());
  if (options.contains("residual_tolerance_pct")) t.residual_pct = options["residual_tolerance_pct"];
  if (options.contains("position_tolerance_deg")) {
    t.position_rad = deg_to_rad(options["position_tolerance_deg"].get<double>());
  }
  if (options.contains("cable_tolerance_m")) t.cable_m = options["cable_tolerance_m"];
  return t;
}

json session_figures(const Session& session, const StartConfiguration& end,
                     const ScoreTolerances& tolerances) {
  double command_end_s = 0.0;
  for (const HeldRates& c : session.commands()) {
    if (std::any_of(c.rate.begin(), c.rate.end(), [](double r) { return r != 0.0; })) {
      command_end_s = static_cast<double>(c.k1) / session.sample_hz();
    }
  }
  const std::vector<Sample>& history = session.history();
  const double window_end_s = history.empty() ? 0.0 : history.back().t_s;
  MetricsSpec spec = spec_of(session.model(), command_end_s, end, tolerances);
  // The window is what the trainee has flown so far.
  spec.window_end_s = window_end_s;
  spec.hold_from_s = std::min(spec.hold_from_s, window_end_s);
  const JointCommands commands = session.joint_commands();
  MetricsSink sink(session.model(), commands, session.start(), spec);
  for (const Sample& s : history) sink.on_sample(s);
  ManeuverMetrics m = sink.result();
  // Still commanding at the end of the history: not settled, whatever the samples say.
  if (command_end_s >= window_end_s) m.settle_time_s = NAN;
  return figures_json(m, command_end_s, window_end_s);
}

json maneuver_figures(const CraneModel& model, const StartConfiguration& start,
                      const StartConfiguration& end, const json& result,
                      const ScoreTolerances& tolerances, double sample_hz) {
  std::istringstream csv(commands_csv(result));
  const JointCommands commands = api::read_command_csv(csv);
  // A result without duration_s (the test stand-in's) ends with its command history.
  const double command_end_s = result.value("duration_s", commands.end_time_s());
  const MetricsSpec spec = spec_of(model, command_end_s, end, tolerances);
  const ManeuverMetrics m = evaluate_maneuver(model, commands, start, spec, sample_hz);
  return figures_json(m, command_end_s, spec.window_end_s);
}

}  // namespace swingfree::server
