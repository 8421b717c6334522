// The maneuver solvers a service or an offline precompute can run, by name, and the cache key
// they file results under. Shared by swingfree-server and `swingfree precompute`, so both write
// the same keys into the same database.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "swingfree/server/maneuver_solver.hpp"

namespace swingfree::server {

// Solver names; the first is the default.
const std::vector<std::string>& solver_names();

// The solver of that name, or nullptr for an unknown name.
std::unique_ptr<ManeuverSolver> make_solver(const std::string& name);

// SHA-256 (hex) of the solver version and the canonical request text: the maneuver cache key.
// A new solver version never serves an old result.
std::string maneuver_key(const ManeuverSolver& solver, const std::string& canonical_request);

// The text a result is cached as: the solver's result without the measurement of the run that
// computed it (solver.wall_time_s). A cached result is then a function of its key alone, so
// databases computed on different machines or in shards hold the same bytes for a key and
// copies of one are interchangeable.
std::string cached_result_text(nlohmann::json result);

}  // namespace swingfree::server
