// The seam between the service machinery (queue, cache, HTTP) and the maneuver computation. The
// service never looks inside a request or a result except for the result's command history
// (`commands`, see commands_csv.hpp); everything else is the solver's.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "swingfree/api/input_error.hpp"

namespace swingfree::server {

// Progress of a running solve: fraction done in 0..1 and model evaluations so far.
using ProgressFn = std::function<void(double fraction, std::int64_t evaluations)>;
// Polled by the solver; true means "stop now" (cancelled, timed out or shutting down).
using StopFn = std::function<bool()>;

class ManeuverSolver {
 public:
  virtual ~ManeuverSolver() = default;

  // Names the algorithm and its settings. Part of every cache key: a new version, new keys.
  virtual std::string version() const = 0;

  // Validates a request body and returns its canonical form: every default filled in, the model
  // resolved to its full parameter set, start and end quantized, so that two requests with the
  // same physics give byte-identical dumps. Throws api::InputError naming the offending field.
  virtual nlohmann::json canonicalize(const nlohmann::json& body) const = 0;

  // Computes the maneuver for a canonical request. Must call should_stop at least every 100 ms
  // and return soon after it says true (the service then discards the result). The result holds
  // `commands: {sample_hz, t[], slew_rate[], luff_rate[], hoist_rate[]}` (s, deg/s, deg/s, m/s).
  // Throws std::exception on failure; its what() becomes the job's error.
  virtual nlohmann::json solve(const nlohmann::json& canonical_request,
                               const ProgressFn& progress, const StopFn& should_stop) = 0;

  // The version stored with the result of a canonical request: version() unless a solver
  // computes several kinds of result.
  virtual std::string result_version(const nlohmann::json& canonical_request) const {
    (void)canonical_request;
    return version();
  }
};

}  // namespace swingfree::server
