#include "swingfree/server/solver_registry.hpp"

#include <functional>
#include <utility>

#include "swingfree/server/optimizer_solver.hpp"
#include "swingfree/server/sha256.hpp"
#include "swingfree/server/simulation_solver.hpp"

namespace swingfree::server {

namespace {

using Factory = std::function<std::unique_ptr<ManeuverSolver>()>;

// "optimizer" is the service's solver; "simulate" flies one fixed profile per request: jobs of
// controllable length for tests.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> entries = {
      {"optimizer", [] { return std::make_unique<OptimizerSolver>(); }},
      {"simulate", [] { return std::make_unique<SimulationSolver>(); }},
  };
  return entries;
}

}  // namespace

const std::vector<std::string>& solver_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : registry()) out.push_back(entry.first);
    return out;
  }();
  return names;
}

std::unique_ptr<ManeuverSolver> make_solver(const std::string& name) {
  for (const auto& [entry_name, make] : registry()) {
    if (entry_name == name) return make();
  }
  return nullptr;
}

std::string maneuver_key(const ManeuverSolver& solver, const std::string& canonical_request) {
  return sha256_hex(solver.version() + "\n" + canonical_request);
}

std::string cached_result_text(nlohmann::json result) {
  const auto solver_info = result.find("solver");
  if (solver_info != result.end() && solver_info->is_object()) solver_info->erase("wall_time_s");
  return result.dump();
}

}  // namespace swingfree::server
