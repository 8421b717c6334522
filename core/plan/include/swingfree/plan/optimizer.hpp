// The maneuver optimizer, with the crane simulation in the loop. `residual`: bang-coast-bang
// parameters per axis (the seed paper's problem) from a fixed start set (its Tables 4 and 6 and
// a Halton sequence) polished by NLopt's BOBYQA. `min_time`: shaped speed steps solved for zero
// residual swing and held joints, fastest coast speed first; the bang-coast-bang continuation
// where they miss. Deterministic (no random numbers) and reentrant (no globals), so worker
// threads may each run one. Method and figures: docs/optimizer.md.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "swingfree/plan/maneuver.hpp"
#include "swingfree/plan/metrics.hpp"
#include "swingfree/plan/plan_evaluation.hpp"

namespace swingfree {

// Identifies the optimizer's algorithm; part of cache keys, so it changes with any change of
// results.
inline constexpr const char* kSolverVersion = "swingfree-opt/25";

// Called after every cost evaluation with the fraction of the evaluation budget used (0..1) and
// the evaluations so far. Returning false cancels; the optimizer then returns within one
// evaluation (milliseconds) with SolverInfo::cancelled set.
using ProgressCallback = std::function<bool(double fraction, int evaluations)>;

// Search effort. The defaults are the benchmarked ones (docs/benchmarks.md).
struct OptimizerSettings {
  int global_samples{40};         // Halton points besides the paper seeds
  // Best start points polished locally. Γ has many near-equal minima: on the paper's case the
  // 44 starts polish to 0.00022-0.0005 rad s at durations 4.2-4.7 s, and the start's own cost
  // ranks them poorly (the lowest came from the 9th-ranked start), so ten are polished.
  int polished_starts{10};
  int local_max_evaluations{200};  // per local polish
  // Over all phases. The min_time families' solves on other paths (optimizer.cpp) take 8,000 and
  // more on some of the workspace sweep's longest slews; most requests take a few hundred.
  int max_evaluations{12000};
  double min_time_resolution_s{0.02};  // min_time stops once its time step is below this
  int step_max_evaluations{80};  // per min_time continuation polish (one shortening step)
  // min_time continuation chains, each from another start point feasible at max_duration; the
  // shortest result wins. More chains cost evaluations and never lengthen the result.
  int min_time_chains{1};
  // Residual window, in pendulum periods, that continuation trials are scored on; the plan a
  // step accepts is checked on the full window (kResidualWindowPeriods). The residual amplitude
  // of the undamped pendulum shows within the first periods; only the joints' slow creep needs
  // the full window.
  double min_time_screen_periods{1.5};
  // A continuation polish ends this many evaluations after its first feasible plan (< 0: runs
  // to its ftol or budget).
  int step_evaluations_after_feasible{8};
};

struct SolverInfo {
  std::string version{kSolverVersion};
  std::string global_algorithm;  // the start set
  std::string local_algorithm;   // NLopt's name of the polish
  std::string stop_reason;       // why it stopped, in words
  int evaluations{0};            // simulated cost evaluations (robust: one per cable set)
  double wall_time_s{0.0};
  bool feasible{true};  // min_time: the tolerances were met; residual: always true
  // min_time: each tolerance the plan misses, in words with values in user units
  // (tolerance_violations()); empty when feasible.
  std::vector<std::string> violations;
  bool cancelled{false};
};

// Worst case over the robust option's cable lengths, on the optimization model.
struct RobustSummary {
  std::vector<double> cable_lengths_m;  // start cable lengths evaluated
  double worst_residual_fraction_pct{0.0};  // max over lengths and both components
  double worst_residual_cost_rad_s{0.0};    // max Γ over lengths
};

struct ManeuverResult {
  ManeuverPlan plan;
  double duration_s{0.0};             // the latest axis' tf
  // The speed-limited optimum on the linear pendulum (reference_duration.hpp): how far the plan
  // is from the physical limit.
  double reference_duration_s{0.0};
  ManeuverMetrics metrics_model;      // on the request's model, at the request's cable length
  ManeuverMetrics metrics_servo;      // the same model with ActuatorModel::servo
  std::optional<RobustSummary> robust;  // with robust_cable_m
  CommandHistory commands;             // at the request's sample_hz
  SolverInfo solver;
};

// Optimizes a request. Precondition: validate(request) is empty; otherwise throws
// std::invalid_argument naming the first issue (a programmer error: callers validate first).
ManeuverResult optimize(const ManeuverRequest& request, const ProgressCallback& progress = {},
                        const OptimizerSettings& settings = {});

// The seed paper's optimal parameters (Tables 4 and 6) as plans for the request, each column's
// times scaled by max_duration / that column's duration: start points of the search.
std::vector<ManeuverPlan> paper_seed_plans(const ManeuverRequest& request);

}  // namespace swingfree
