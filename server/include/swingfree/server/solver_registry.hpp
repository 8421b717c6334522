// The maneuver solvers a service or an offline precompute can run, by name, and the cache key
// they file results under. Shared by swingfree-server and `swingfree precompute`, so both write
// the same keys into the same database.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "swingfree/server/maneuver_solver.hpp"

namespace swingfree::server {

// Solver names; the first is the default.
const std::vector<std::string>& solver_names();

// The solver of that name, or nullptr for an unknown name.
std::unique_ptr<ManeuverSolver> make_solver(const std::string& name);

// SHA-256 (hex) of the solver version and the canonical request text: the maneuver cache key.
// A new solver version never serves an old result.
std::string maneuver_key(const ManeuverSolver& solver, const std::string& canonical_request);

}  // namespace swingfree::server
