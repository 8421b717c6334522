#include "swingfree/server/optimizer_solver.hpp"

#include "swingfree/api/maneuver_json.hpp"
#include "swingfree/api/maneuver_result_json.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree::server {

std::string OptimizerSolver::version() const { return kSolverVersion; }

nlohmann::json OptimizerSolver::canonicalize(const nlohmann::json& body) const {
  return api::maneuver_request_to_json(api::parse_maneuver_request(body));
}

nlohmann::json OptimizerSolver::solve(const nlohmann::json& canonical_request,
                                      const ProgressFn& progress, const StopFn& should_stop) {
  const ManeuverRequest request = api::parse_maneuver_request(canonical_request);
  // The optimizer reports after every evaluation (about a millisecond apart): the stop check
  // rides on it.
  const ManeuverResult result = optimize(request, [&](double fraction, int evaluations) {
    progress(fraction, evaluations);
    return !should_stop();
  });
  return api::maneuver_result_to_json(request, result);
}

}  // namespace swingfree::server
