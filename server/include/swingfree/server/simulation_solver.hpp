// A test ManeuverSolver (`--solver simulate`) that does real but simple work: it flies one fixed
// bang-coast-bang maneuver (no optimization) on a preset crane model and reports the run. The
// integration tests use it because `options.simulated_duration` makes a job's run time
// controllable (seconds of work for kill -9, cancel and timeout scenarios); the service's default
// solver is the optimizer (optimizer_solver.hpp).
//
// Request (every field but start and end optional):
//   {"start": {"slew": deg, "luff": deg, "hoist": m}, "end": {...},
//    "model": preset name or model JSON (docs/model-json.md), default "paper-servo",
//    "options": {"max_duration": s, "sample_hz": Hz, "simulated_duration": s}}
// Each axis moves end - start with a bang-coast-bang profile ending at max_duration whose two
// pulses last one pendulum period each (at most half of max_duration).
#pragma once

#include "swingfree/server/maneuver_solver.hpp"

namespace swingfree::server {

class SimulationSolver : public ManeuverSolver {
 public:
  std::string version() const override;
  nlohmann::json canonicalize(const nlohmann::json& body) const override;
  nlohmann::json solve(const nlohmann::json& canonical_request, const ProgressFn& progress,
                       const StopFn& should_stop) override;
};

}  // namespace swingfree::server
