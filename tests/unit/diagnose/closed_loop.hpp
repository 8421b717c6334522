// The closed loop of a diagnosis: runs of a true crane (the independent engine) are diagnosed
// against a nominal model, the calibrated model goes through the model JSON the CLI writes, a
// maneuver is optimized on the nominal and on the calibrated model, and both plans are flown on
// the true crane. A calibrated model is worth its name when its plan is swing-free there.
#pragma once

#include <string>
#include <vector>

#include "independent_crane/crane.hpp"
#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/plan/maneuver.hpp"
#include "swingfree/plan/metrics.hpp"
#include "synthetic_runs.hpp"

namespace swingfree::testing {

struct ClosedLoopCase {
  std::string name;    // e.g. "motor_lag(slew)"
  std::string effect;  // the true effect in words, with its value
  independent_crane::Crane truth{};
  CraneModel nominal{};
  SyntheticSpec spec{};      // the diagnosed runs
  ManeuverRequest request{};  // the maneuver (its model is replaced by nominal / calibrated)
  // Whether the nominal model's plan is expected to fail on the true crane. A sensor effect moves
  // no load, so its nominal plan is as good there as on the nominal model.
  bool nominal_plan_fails{true};
  // Whether the request's objective holds the joints on target (min_time); the residual
  // objective scores the swing only.
  bool holds_joints{true};
};

// One plan flown on the true crane.
struct FlownPlan {
  bool feasible{false};  // the optimizer met its tolerances on its own model
  double duration_s{0.0};
  ManeuverMetrics on_truth{};  // flown on the independent engine with the true effects
  // The larger held slew / luff error on the true crane, deg.
  double held_joint_error_deg() const;
};

struct ClosedLoopResult {
  DiagnosisReport report{};
  CraneModel calibrated{};  // read back from the model JSON of the report's calibrated model
  FlownPlan nominal_plan{};
  FlownPlan calibrated_plan{};
};

// The maneuver of the closed-loop cases: the seed paper's (slew 0 -> 40 deg, luff 65 -> 35 deg,
// cable 1 m), with the request's default min_time options.
ManeuverRequest paper_maneuver();

// Single effects of each stage on the servo model (actuator: motor lag, transport delay, speed
// saturation of the slew; payload: cable length offset, swing damping; sensor: offset), and the
// paper's story: the ideal-actuator model against the servo crane, with min_time and with the
// paper's residual objective (Method 2, 4.7 s).
std::vector<ClosedLoopCase> closed_loop_cases();

ClosedLoopResult run_closed_loop(const ClosedLoopCase& c);

}  // namespace swingfree::testing
