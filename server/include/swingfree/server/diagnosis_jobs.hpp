// Diagnoses as service jobs (POST /v1/diagnoses). A diagnosis request rides through the same
// queue, job table and results cache as maneuvers: its canonical form is one JSON object
// {"diagnosis": {...}}, which no maneuver request can be (their parsers reject unknown keys), and
// ServiceSolver sends each job to the right computation.
//
// Request body (docs/service.md):
//   {"model": preset name | model JSON (the nominal model),
//    "runs": [{"name": "r1", "csv": "<run-log CSV text>"}, ...]   (at least two),
//    "holdout": ["r3", ...]   (optional; default leave-one-run-out),
//    "max_effects": 0..14     (optional)}
#pragma once

#include <memory>
#include <string_view>

#include "swingfree/server/maneuver_solver.hpp"

namespace swingfree::server {

// Names the diagnosis algorithm inside its canonical requests (so in their cache keys).
inline constexpr const char* kDiagnosisVersion = "swingfree-diag/6";

// Validates a diagnosis body (InputError naming the field, e.g. "runs[1].csv: line 7, column
// t") and returns its canonical form: the model resolved, the runs' CSV text as sent.
nlohmann::json canonical_diagnosis_request(const nlohmann::json& body);

// True for the canonical form of a diagnosis request, as JSON or as its dump.
bool is_diagnosis_request(const nlohmann::json& canonical);
bool is_diagnosis_request_text(std::string_view canonical_text);

// The solver the job service runs: diagnoses itself, everything else by the maneuver solver
// (whose version and canonical form it keeps, so maneuver keys stay the same).
class ServiceSolver : public ManeuverSolver {
 public:
  explicit ServiceSolver(std::unique_ptr<ManeuverSolver> maneuvers);
  std::string version() const override;
  nlohmann::json canonicalize(const nlohmann::json& body) const override;
  nlohmann::json solve(const nlohmann::json& canonical_request, const ProgressFn& progress,
                       const StopFn& should_stop) override;
  // kDiagnosisVersion for diagnoses: how the results cache tells them from maneuvers.
  std::string result_version(const nlohmann::json& canonical_request) const override;

 private:
  std::unique_ptr<ManeuverSolver> maneuvers_;
};

}  // namespace swingfree::server
