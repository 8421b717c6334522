// The service's real solver: the core maneuver optimizer behind the ManeuverSolver seam.
// Requests and results are the optimizer's wire format (api/maneuver_json.hpp,
// api/maneuver_result_json.hpp); the canonical request is maneuver_request_to_json's.
#pragma once

#include "swingfree/server/maneuver_solver.hpp"

namespace swingfree::server {

class OptimizerSolver : public ManeuverSolver {
 public:
  std::string version() const override;
  nlohmann::json canonicalize(const nlohmann::json& body) const override;
  nlohmann::json solve(const nlohmann::json& canonical_request, const ProgressFn& progress,
                       const StopFn& should_stop) override;
};

}  // namespace swingfree::server
