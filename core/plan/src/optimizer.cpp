#include "swingfree/plan/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>

#include "family_search.hpp"
#include "pulse_family.hpp"
#include "shaped_family.hpp"
#include "swingfree/plan/plan_encoding.hpp"
#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/sim/nlopt_local.hpp"

namespace swingfree {

namespace {

// A diverged or incomplete simulation: worse than any real maneuver, yet finite so that the
// local polish's models stay well defined.
constexpr double kDivergedCost = 1e9;
// A min_time polish stops early once every constraint ratio is below this: the margin leaves
// room for the next, shorter time limit.
constexpr double kEarlySuccessRatio = 0.6;
constexpr nlopt_algorithm kLocalAlgorithm = NLOPT_LN_BOBYQA;
// Relative cost change that ends a polish. Γ needs no more than 1e-4 (1e-6 spent 643 instead of
// 506 evaluations on the paper case for the same plan). A min_time polish searches a thin
// feasible sliver and must not stop early: at 1e-4, no start became feasible from max_duration
// 4.95 s on the paper case.
constexpr double kResidualFtolRel = 1e-4;
constexpr double kMinTimeFtolRel = 1e-6;
// A path through a family's solve: the weight of the joints' residual rows against the swing
// samples (family_search.hpp) and how the seeds share a drain between the spikes (DrainSplit).
struct SolvePath {
  double joint_row_weight;
  detail::DrainSplit split;
};
// The first solves weigh a joint's rows as the swing samples are weighed and seed a drain in the
// spike after the end.
constexpr SolvePath kFirstPath{1.0, detail::DrainSplit::end_spike};
// Where no min_time family's plan ends within the families' target (the second yardstick Y2, or
// the reference duration) under `saturation: allowed`, the families are solved again on these
// paths in this order until one does: the same tolerances, other paths through the solve. Over
// the workspace sweep's draws each weight and each split brought plans within Y2 that the others
// missed (docs/optimizer.md, "Solving again on other paths"). A halved drain is tried only in a
// family whose seeds drained.
constexpr SolvePath kOtherPaths[] = {
    {1.0, detail::DrainSplit::halves}, {2.0, detail::DrainSplit::end_spike},
    {2.0, detail::DrainSplit::halves}, {4.0, detail::DrainSplit::end_spike},
    {4.0, detail::DrainSplit::halves}, {8.0, detail::DrainSplit::end_spike},
    {8.0, detail::DrainSplit::halves}, {0.5, detail::DrainSplit::end_spike},
    {0.5, detail::DrainSplit::halves}, {1.5, detail::DrainSplit::end_spike},
    {1.5, detail::DrainSplit::halves}, {3.0, detail::DrainSplit::end_spike},
    {3.0, detail::DrainSplit::halves}};

// Seed paper Tables 4 and 6: tp1, tp2, tf (s) for slew and luff.
struct PaperColumn {
  double slew[3];
  double luff[3];
};
constexpr PaperColumn kPaperColumns[] = {
    {{3.19, 1.93, 5.88}, {2.84, 1.46, 5.31}},  // Method 1, optimized without actuator dynamics
    {{3.46, 1.99, 5.78}, {2.39, 1.69, 5.36}},  // Method 1, with actuator dynamics
    {{1.67, 1.92, 4.56}, {1.84, 1.68, 4.04}},  // Method 2, without actuator dynamics
    {{1.73, 2.58, 4.66}, {1.59, 1.28, 3.47}},  // Method 2, with actuator dynamics
};

// k-th point (k >= 1) of the Halton sequence in `dim` dimensions.
void halton_point(int k, int dim, double* out) {
  static constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
  for (int d = 0; d < dim; ++d) {
    const int base = kPrimes[d % 16];
    double f = 1.0, v = 0.0;
    for (int i = k; i > 0; i /= base) {
      f /= base;
      v += f * (i % base);
    }
    out[d] = v;
  }
}

struct Candidate {
  std::vector<double> x;  // box point
  double cost{kDivergedCost};
  double time_limit_s{0.0};  // the time limit x decodes with
};

// The cost of box points for one request, with the evaluation count, progress and the stop rule.
class Search {
 public:
  Search(const ManeuverRequest& r, const ProgressCallback& progress,
         const OptimizerSettings& settings)
      : r_(r),
        progress_(progress),
        settings_(settings),
        encoding_(r, r.objective == Objective::min_time &&
                         r.model.actuators.model == ActuatorModel::servo),
        cables_(design_cable_lengths(r)) {}

  const PlanEncoding& encoding() const { return encoding_; }
  int evaluations() const { return evaluations_; }
  bool cancelled() const { return cancelled_; }
  bool budget_spent() const { return evaluations_ >= settings_.max_evaluations; }
  bool must_stop() const { return cancelled_ || budget_spent() || early_success_; }

  // min_time state: the time limit of decode and the best plan meeting the tolerances.
  void set_time_limit(double t_s) {
    time_limit_s_ = t_s;
    early_success_ = false;
    found_feasible_ = false;
    evaluations_since_feasible_ = 0;
  }
  double time_limit_s() const { return time_limit_s_; }
  // Whether the best feasible plan also meets the tolerances on the full residual window: one
  // more simulation, counted as an evaluation, when trials are screened on a shorter one.
  bool confirm_best_feasible() {
    if (!found_feasible_ || screen_periods_ >= kResidualWindowPeriods) return found_feasible_;
    ++evaluations_;
    double worst_ratio = 0.0;
    constraint_sum(encoding_.decode(best_feasible_.x.data(), best_feasible_.time_limit_s),
                   kResidualWindowPeriods, &worst_ratio);
    return worst_ratio <= 1.0;
  }
  const Candidate& best_feasible() const { return best_feasible_; }
  double best_feasible_duration_s() const { return best_feasible_duration_s_; }
  // Drops the best feasible plan, so that the next time limit collects its own.
  void forget_feasible() { best_feasible_ = Candidate{}; }

  // Trials whose cost is sure to exceed `cut_above` (and, for min_time, that are sure to be
  // infeasible) stop simulating there and return a lower bound above it: all that a ranking of
  // the best few needs. A local polish needs exact costs: kDivergedCost turns cutting off.
  void set_cut(double cut_above) { cut_above_ = cut_above; }
  // min_time: the residual window, in periods, that trials are scored on (see constraint_cost).
  void set_screen_periods(double periods) { screen_periods_ = periods; }
  // min_time: a polish stops this many evaluations after its first feasible plan (< 0: never).
  void set_stop_after_feasible(int evaluations) { stop_after_feasible_ = evaluations; }

  double cost(const double* x) {
    const ManeuverPlan plan = encoding_.decode(x, time_limit_s_);
    const double c = r_.objective == Objective::residual ? residual_cost(plan)
                                                         : constraint_cost(plan, x);
    count_evaluation();
    return c;
  }

  // Counts one simulation of a plan and reports progress; false once the search must end
  // (cancelled or out of budget).
  bool count_evaluation() {
    ++evaluations_;
    if (progress_) {
      const double fraction =
          std::min(1.0, static_cast<double>(evaluations_) / settings_.max_evaluations);
      if (!progress_(fraction, evaluations_)) cancelled_ = true;
    }
    return !cancelled_ && !budget_spent();
  }

  detail::LocalOutcome polish(const std::vector<double>& x0, int max_evaluations) {
    detail::LocalSearch search;
    search.algorithm = kLocalAlgorithm;
    search.max_evaluations = max_evaluations;
    search.ftol_rel = r_.objective == Objective::min_time ? kMinTimeFtolRel : kResidualFtolRel;
    return detail::minimize_in_unit_box(
        search, x0, [this](const double* x) { return cost(x); },
        [this] { return must_stop(); });
  }

 private:
  // Γ (seed eq 12); robust: the worst residual fraction over the design cable lengths, which
  // unlike Γ compares lengths whose swing during the maneuver differs (and is what is reported).
  double residual_cost(const ManeuverPlan& plan) const {
    const bool robust = cables_.size() > 1;
    const auto value = [robust](const ManeuverMetrics& m) {
      return robust ? m.max_residual_fraction_pct() : m.residual_cost_rad_s;
    };
    double worst = 0.0;
    const MetricsStop stop = [&](const ManeuverMetrics& so_far) {
      return std::max(worst, value(so_far)) > cut_above_;
    };
    for (double cable : cables_) {
      const ManeuverMetrics m = evaluate_plan_at_cable(r_, plan, r_.model, cable, stop);
      const double bound = std::max(worst, value(m));
      if (!m.completed && bound > cut_above_) return std::min(bound, kDivergedCost);
      if (!m.completed || !std::isfinite(m.residual_cost_rad_s)) return kDivergedCost;
      worst = std::max(worst, value(m));
    }
    return worst;
  }

  // Sum of squared constraint ratios of one run (residual fractions over their tolerance, joint
  // errors held from one period after tf to the window end over theirs), and the largest ratio.
  // Both only grow while the run streams past tf. Each swing component counts against its own
  // peak: stricter than the tolerance (which refers to the larger peak), so a plan feasible here
  // is feasible there, and BOBYQA's models of two separate ratios led it to feasible plans where
  // the single larger-peak ratio did not (no start polished into feasibility on the paper case).
  void add_constraint_ratios(const ManeuverMetrics& m, double* sum, double* worst_ratio) const {
    const double tol[kAxisCount] = {r_.position_tolerance_rad, r_.position_tolerance_rad,
                                    r_.cable_tolerance_m};
    double ratios[2 + kAxisCount] = {
        m.residual_fraction_tangential_pct / r_.residual_tolerance_pct,
        m.residual_fraction_radial_pct / r_.residual_tolerance_pct};
    for (int a = 0; a < kAxisCount; ++a) {
      ratios[2 + a] = std::max(m.held_joint_error[a], std::abs(m.final_joint_error[a])) / tol[a];
    }
    for (double q : ratios) {
      *sum += q * q;
      *worst_ratio = std::max(*worst_ratio, q);
    }
  }

  // Sum of squared constraint ratios over the design cable lengths on a residual window of
  // `periods` periods, and the largest ratio (*worst_ratio). A run sure to exceed cut_above_ and
  // to be infeasible stops there and returns a lower bound; a diverged run costs kDivergedCost.
  double constraint_sum(const ManeuverPlan& plan, double periods, double* worst_ratio) const {
    double sum = 0.0;
    *worst_ratio = 0.0;
    const MetricsStop stop = [&](const ManeuverMetrics& so_far) {
      // Cut only what is already infeasible: feasibility is decided exactly.
      double partial = sum, partial_worst = 0.0;
      add_constraint_ratios(so_far, &partial, &partial_worst);
      return partial > cut_above_ && partial_worst > 1.0;
    };
    for (double cable : cables_) {
      const ManeuverMetrics m = evaluate_plan_at_cable(r_, plan, r_.model, cable, stop, periods);
      double partial = sum, partial_worst = 0.0;
      add_constraint_ratios(m, &partial, &partial_worst);
      if (!m.completed) {
        *worst_ratio = kDivergedCost;  // an incomplete run is never feasible
        return partial > cut_above_ && partial_worst > 1.0 ? std::min(partial, kDivergedCost)
                                                           : kDivergedCost;
      }
      add_constraint_ratios(m, &sum, worst_ratio);
      if (!std::isfinite(sum)) return kDivergedCost;
    }
    return sum;
  }

  // min_time's cost: the sum of squared constraint ratios over the design cable lengths;
  // feasible when every ratio is at most 1. Holding, not just ending, on target: a slew that
  // creeps onto its target only at the window end is not done at tf (docs/optimizer.md).
  // Trials are scored on the screening window; confirm_best_feasible() checks the full one.
  double constraint_cost(const ManeuverPlan& plan, const double* x) {
    double worst_ratio = 0.0;
    const double sum = constraint_sum(plan, screen_periods_, &worst_ratio);
    if (worst_ratio <= 1.0 && sum < best_feasible_.cost) {
      found_feasible_ = true;
      best_feasible_.cost = sum;
      best_feasible_.x.assign(x, x + encoding_.dimension());
      best_feasible_.time_limit_s = time_limit_s_;
      best_feasible_duration_s_ = plan.duration_s();
    }
    if (worst_ratio <= kEarlySuccessRatio) early_success_ = true;
    if (found_feasible_ && stop_after_feasible_ >= 0 &&
        ++evaluations_since_feasible_ > stop_after_feasible_) {
      early_success_ = true;
    }
    return sum;
  }

  const ManeuverRequest& r_;
  const ProgressCallback& progress_;
  const OptimizerSettings& settings_;
  PlanEncoding encoding_;
  std::vector<double> cables_;
  double time_limit_s_{0.0};
  int evaluations_{0};
  bool cancelled_{false};
  bool early_success_{false};
  bool found_feasible_{false};
  Candidate best_feasible_{};
  double best_feasible_duration_s_{0.0};
  double cut_above_{kDivergedCost};
  double screen_periods_{kResidualWindowPeriods};
  int stop_after_feasible_{-1};
  int evaluations_since_feasible_{0};
};

// Global phase: the paper seeds and Halton points, best first.
std::vector<Candidate> rank_start_points(Search& search, const ManeuverRequest& r,
                                         const OptimizerSettings& settings) {
  const int n = search.encoding().dimension();
  std::vector<Candidate> points;
  for (const ManeuverPlan& seed : paper_seed_plans(r)) {
    points.push_back({search.encoding().encode(seed, search.time_limit_s()), kDivergedCost,
                      search.time_limit_s()});
  }
  for (int k = 1; k <= settings.global_samples; ++k) {
    Candidate c;
    c.time_limit_s = search.time_limit_s();
    c.x.resize(static_cast<std::size_t>(n));
    halton_point(k, n, c.x.data());
    points.push_back(std::move(c));
  }
  // Only the best `polished_starts` are used: a point is cut once it cannot be among them.
  const std::size_t kept = static_cast<std::size_t>(std::max(1, settings.polished_starts));
  std::vector<double> best_costs;  // the lowest costs so far, ascending, at most `kept`
  for (Candidate& c : points) {
    if (search.must_stop()) break;
    search.set_cut(best_costs.size() < kept ? kDivergedCost : best_costs.back());
    c.cost = search.cost(c.x.data());
    best_costs.insert(std::upper_bound(best_costs.begin(), best_costs.end(), c.cost), c.cost);
    if (best_costs.size() > kept) best_costs.pop_back();
  }
  search.set_cut(kDivergedCost);
  std::stable_sort(points.begin(), points.end(),
                   [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  return points;
}

// Residual objective: polish the best starts, keep the lowest Γ.
Candidate minimize_residual(Search& search, const ManeuverRequest& r,
                            const OptimizerSettings& settings, std::string* stop_reason) {
  search.set_time_limit(time_horizon_s(r));
  std::vector<Candidate> starts = rank_start_points(search, r, settings);
  Candidate best = starts.front();
  nlopt_result best_status = NLOPT_SUCCESS;
  const int polished = std::min<int>(settings.polished_starts, static_cast<int>(starts.size()));
  for (int i = 0; i < polished && !search.must_stop(); ++i) {
    const detail::LocalOutcome out = search.polish(starts[i].x, settings.local_max_evaluations);
    if (out.cost < best.cost) {
      best = {out.x, out.cost, time_horizon_s(r)};
      best_status = out.status;
    }
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "polished the %d best of %zu start points; best polish: %s",
                polished, starts.size(), detail::nlopt_status_text(best_status).c_str());
  *stop_reason = buf;
  return best;
}

// A feasible plan as a box point at its own duration: the critical axis' tf coordinate is 1, so
// decoding it at a shorter limit compresses the plan, and points of successive steps share one
// parameterization (what the secant predictor needs).
Candidate at_own_duration(const Search& search, const Candidate& c, double duration_s) {
  const ManeuverPlan plan = search.encoding().decode(c.x.data(), c.time_limit_s);
  return {search.encoding().encode(plan, duration_s), c.cost, duration_s};
}

// The continuation's warm start for time limit `limit_s`: the secant through the last two
// feasible plans extrapolated to the limit, or the current plan compressed to it. The feasible
// set at a time limit is a thin sliver that moves with the limit (a box step of 0.005 already
// leaves it), so following its motion lands far closer than compressing alone.
std::vector<double> predict(const Candidate& previous, const Candidate& current, double limit_s) {
  std::vector<double> x = current.x;
  const double span = current.time_limit_s - previous.time_limit_s;
  if (previous.x.size() != x.size() || span == 0.0) return x;
  const double f = (limit_s - current.time_limit_s) / span;
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] = std::clamp(current.x[i] + f * (current.x[i] - previous.x[i]), 0.0, 1.0);
  }
  return x;
}

// One predictor-corrector continuation on the duration from the feasible plan `from`: shorten
// the time limit by a step, polish from the predicted plan (trials scored on the screening
// window, the polish ending soon after its first feasible plan), accept the best feasible plan
// once it also holds on the full window, grow the step on success and halve it on failure.
// Returns the last accepted plan, at its own duration (*duration_s).
Candidate run_chain(Search& search, const ManeuverRequest& r, const OptimizerSettings& settings,
                    const Candidate& from, double from_duration_s, double* duration_s) {
  double current_duration = from_duration_s;
  Candidate current = at_own_duration(search, from, current_duration);
  Candidate previous;
  const double floor_s = kinematic_lower_bound_s(r);
  double step = 0.05 * time_horizon_s(r);
  search.set_screen_periods(settings.min_time_screen_periods);
  search.set_stop_after_feasible(settings.step_evaluations_after_feasible);
  while (step >= settings.min_time_resolution_s && !search.cancelled() && !search.budget_spent()) {
    const double limit = current_duration - step;
    if (limit <= floor_s) {
      step *= 0.5;
      continue;
    }
    search.set_time_limit(limit);
    search.forget_feasible();
    search.polish(predict(previous, current, limit), settings.step_max_evaluations);
    if (search.confirm_best_feasible()) {
      previous = current;
      current_duration = search.best_feasible_duration_s();
      current = at_own_duration(search, search.best_feasible(), current_duration);
      step *= 1.5;
    } else {
      step *= 0.5;
    }
  }
  search.set_screen_periods(kResidualWindowPeriods);
  search.set_stop_after_feasible(-1);
  *duration_s = current_duration;
  return current;
}

// min_time over bang-coast-bang plans: polish the best start points at the time horizon, in
// rank order, until `min_time_chains` of them met the tolerances (at most polished_starts per
// chain), run a continuation chain from each and keep the shortest result. The first chain does
// not depend on the others, so more chains never give a longer maneuver.
bool minimize_time_bang_coast_bang(Search& search, const ManeuverRequest& r,
                                   const OptimizerSettings& settings, ManeuverPlan* plan,
                                   std::string* stop_reason) {
  search.set_time_limit(time_horizon_s(r));
  const std::vector<Candidate> starts = rank_start_points(search, r, settings);
  const int chains = std::max(1, settings.min_time_chains);
  const int tried =
      std::min<int>(settings.polished_starts * chains, static_cast<int>(starts.size()));
  Candidate best;
  double best_duration = 0.0;
  int chains_run = 0;
  for (int i = 0; i < tried && chains_run < chains && !search.cancelled() && !search.budget_spent();
       ++i) {
    search.set_time_limit(time_horizon_s(r));
    search.forget_feasible();
    search.polish(starts[i].x, settings.local_max_evaluations);
    if (!search.confirm_best_feasible()) continue;
    double duration = 0.0;
    const Candidate end = run_chain(search, r, settings, search.best_feasible(),
                                    search.best_feasible_duration_s(), &duration);
    if (chains_run == 0 || duration < best_duration) {
      best = end;
      best_duration = duration;
    }
    ++chains_run;
  }
  if (chains_run == 0) {
    *stop_reason = "no bang-coast-bang plan within the time horizon met the tolerances";
    *plan = search.encoding().decode(starts.front().x.data(), starts.front().time_limit_s);
    return false;
  }
  char buf[160];
  if (search.budget_spent()) {
    std::snprintf(buf, sizeof buf, "evaluation budget of %d reached", settings.max_evaluations);
  } else {
    std::snprintf(buf, sizeof buf, "%d continuation chain(s); time step below %.3f s",
                  chains_run, settings.min_time_resolution_s);
  }
  *stop_reason = buf;
  *plan = search.encoding().decode(best.x.data(), best.time_limit_s);
  return true;
}

// One min_time family's solve on a path (family_search.hpp); `last`: no other family follows.
// *drained: whether the family's seeds gave an axis drain spikes.
detail::FamilySearchOutcome minimize_time_in_family(Search& search, const ManeuverRequest& r,
                                                    Basis basis, bool last, const SolvePath& path,
                                                    double good_enough_s, bool* drained) {
  const auto count = [&search] { return search.count_evaluation(); };
  // Under `saturation: avoid` the shaped steps wait for the servos' slow mode where a move needs
  // it; the pulses overshoot and come back there (return_leg.hpp), and leave the coasts whose
  // seeds still creep to the shaped steps.
  const bool avoid = r.saturation == Saturation::avoid;
  const auto solve = [&](const detail::SolveFamily& family, detail::SlowMode slow_mode) {
    detail::FamilySearchOutcome out = detail::family_min_time(
        r, family, last, slow_mode, path.joint_row_weight, good_enough_s, count);
    *drained = family.seeded_drain_spikes();
    return out;
  };
  if (basis == Basis::shaped_step) {
    return solve(detail::ShapedFamily(r, path.split),
                 avoid ? detail::SlowMode::wait : detail::SlowMode::ignore);
  }
  return solve(detail::PulseFamily(r, path.split),
               avoid ? detail::SlowMode::skip : detail::SlowMode::ignore);
}

// Where the drain spikes of every family miss under `saturation: allowed` (their kicks against
// the stop's swing; no maneuver of the workspace sweep's draws since the spikes became
// triangles), the shaped steps without spikes, waiting at zero command for the servos' slow
// mode: a long plan, not the shortest, but one that holds.
detail::FamilySearchOutcome wait_for_slow_mode(Search& search, const ManeuverRequest& r,
                                               double good_enough_s) {
  const auto count = [&search] { return search.count_evaluation(); };
  return detail::family_min_time(r, detail::ShapedFamily(r, kFirstPath.split, /*drain=*/false),
                                 true, detail::SlowMode::wait, kFirstPath.joint_row_weight,
                                 good_enough_s, count);
}

// min_time in the request's families, in order: the shortest feasible plan wins; without one,
// the plan closest to feasible. A feasible plan within the second yardstick Y2 (the families'
// target, a little above the reference duration) or the reference itself ends the search: the
// next family costs about as much again. Within a family such a plan spares the other seeds at
// its coast speed, for the same reason. Without such a plan, under `saturation: allowed`, the
// families are solved again on other paths (kOtherPaths).
ManeuverPlan minimize_time(Search& search, const ManeuverRequest& r,
                           const OptimizerSettings& settings, double reference_s,
                           SolverInfo* info) {
  std::optional<detail::FamilySearchOutcome> best;
  Basis best_basis = Basis::bang_coast_bang;
  std::string tried;
  const std::vector<Basis> bases = planned_bases(r);
  const double good_enough_s =
      std::max(reference_s, second_duration_yardstick_s(r));
  const auto keep_if_better = [&](detail::FamilySearchOutcome out, Basis basis) {
    const bool better = !best || (out.feasible && !best->feasible) ||
                        (out.feasible && out.plan.duration_s() < best->plan.duration_s()) ||
                        (!out.feasible && !best->feasible && out.worst_ratio < best->worst_ratio);
    if (better) {
      best = std::move(out);
      best_basis = basis;
    }
  };
  const auto good_enough = [&] {
    return best && best->feasible && best->plan.duration_s() <= good_enough_s;
  };
  // Per family: whether its seeds drained so far (a family not solved yet counts as one that did).
  std::map<Basis, bool> drained;
  const auto solve_in = [&](Basis basis, const SolvePath& path) {
    bool seeded_spikes = false;
    detail::FamilySearchOutcome out = minimize_time_in_family(
        search, r, basis, basis == bases.back(), path, good_enough_s, &seeded_spikes);
    drained[basis] = drained[basis] || seeded_spikes;
    return out;
  };
  for (Basis basis : bases) {
    if (search.cancelled() || search.budget_spent()) break;
    detail::FamilySearchOutcome out;
    if (basis == Basis::bang_coast_bang) {
      out.feasible =
          minimize_time_bang_coast_bang(search, r, settings, &out.plan, &out.stop_reason);
      out.worst_ratio = out.feasible ? 1.0 : 1e9;
    } else {
      out = solve_in(basis, kFirstPath);
    }
    tried += (tried.empty() ? "" : ", ") + std::string(basis_name(basis));
    keep_if_better(std::move(out), basis);
    if (good_enough()) break;
  }
  const auto solve_on_other_paths = [&] {
    for (const SolvePath& path : kOtherPaths) {
      for (Basis basis : bases) {
        if (basis == Basis::bang_coast_bang) continue;
        // Without spikes the split changes nothing: the same path again.
        const auto seen = drained.find(basis);
        if (path.split != kFirstPath.split && seen != drained.end() && !seen->second) continue;
        if (good_enough() || search.cancelled() || search.budget_spent()) return;
        keep_if_better(solve_in(basis, path), basis);
        char buf[120];
        std::snprintf(buf, sizeof buf, ", %s with the joints' rows weighted %gx%s",
                      basis_name(basis), path.joint_row_weight,
                      path.split == detail::DrainSplit::halves ? " and the drain halved" : "");
        tried += buf;
      }
    }
  };
  // Under `saturation: avoid` the long moves' plans are set by the servos' slow mode (a wait, or
  // a return leg that drains it): no path is shorter.
  if (r.saturation == Saturation::allowed) solve_on_other_paths();
  const bool shaped = std::find(bases.begin(), bases.end(), Basis::shaped_step) != bases.end();
  if (best && !best->feasible && shaped && r.saturation == Saturation::allowed &&
      r.model.actuators.model == ActuatorModel::servo && !search.cancelled() &&
      !search.budget_spent()) {
    detail::FamilySearchOutcome out = wait_for_slow_mode(search, r, good_enough_s);
    tried += ", shaped_step waiting for the servos' slow mode";
    if (out.feasible || out.worst_ratio < best->worst_ratio) {
      best = std::move(out);
      best_basis = Basis::shaped_step;
    }
  }
  if (!best) {
    info->stop_reason = "cancelled or evaluation budget reached";
    return {};
  }
  info->global_algorithm = "families tried: " + tried;
  info->local_algorithm = best_basis == Basis::bang_coast_bang
                              ? nlopt_algorithm_to_string(kLocalAlgorithm)
                              : "damped Gauss-Newton on the residual swing";
  info->stop_reason = best->stop_reason;
  return best->plan;
}

// A maneuver is planned and judged on the load's swing, not on what the swing sensor reports:
// the sensor's offset and delay change the readings, never the load, and a constant offset would
// read as a swing that never ends.
ManeuverRequest without_swing_sensor(ManeuverRequest r) {
  r.model.effects.sensor_offset_tangential_rad = 0.0;
  r.model.effects.sensor_offset_radial_rad = 0.0;
  r.model.effects.sensor_delay_s = 0.0;
  return r;
}

}  // namespace

std::vector<ManeuverPlan> paper_seed_plans(const ManeuverRequest& r) {
  std::vector<ManeuverPlan> plans;
  for (const PaperColumn& col : kPaperColumns) {
    const double scale = time_horizon_s(r) / std::max(col.slew[2], col.luff[2]);
    ManeuverPlan plan;
    for (int i = 0; i < kAxisCount; ++i) {
      const Axis a = static_cast<Axis>(i);
      AxisManeuver& m = plan.axis[i];
      m.active = axis_moves(r, a);
      m.requested_distance = requested_distance(r, a);
      if (!m.active) continue;
      const double* p = a == Axis::slew ? col.slew : col.luff;  // the hoist borrows the luff's
      m.profile = BangCoastBang{scale * p[0], scale * p[1], scale * p[2],
                                m.requested_distance +
                                    dead_zone_shortfall(r, a, m.requested_distance)};
    }
    plans.push_back(plan);
  }
  return plans;
}

ManeuverResult optimize(const ManeuverRequest& request, const ProgressCallback& progress,
                        const OptimizerSettings& settings) {
  const std::vector<RequestIssue> issues = validate(request);
  if (!issues.empty()) {
    throw std::invalid_argument("invalid maneuver request: " + issues.front().field + ": " +
                                issues.front().message);
  }
  const ManeuverRequest r = without_swing_sensor(request);
  const auto t0 = std::chrono::steady_clock::now();
  Search search(r, progress, settings);
  ManeuverResult result;
  result.reference_duration_s = reference_duration_s(r);
  if (r.objective == Objective::residual) {
    result.solver.global_algorithm = "paper seeds + Halton start set";
    result.solver.local_algorithm = nlopt_algorithm_to_string(kLocalAlgorithm);
    const Candidate best = minimize_residual(search, r, settings, &result.solver.stop_reason);
    result.plan = search.encoding().decode(best.x.data(), best.time_limit_s);
  } else {
    result.plan = minimize_time(search, r, settings, result.reference_duration_s, &result.solver);
  }
  result.duration_s = result.plan.duration_s();
  result.metrics_model = evaluate_plan(r, result.plan, r.model);
  if (r.model.actuators.model == ActuatorModel::servo) {
    result.metrics_servo = result.metrics_model;
  } else {
    CraneModel servo = r.model;
    servo.actuators.model = ActuatorModel::servo;
    result.metrics_servo = evaluate_plan(r, result.plan, servo);
  }
  // The plan on each design cable length, flown once for the robust summary and the tolerances;
  // without the robust option that is the request's own run.
  const std::vector<double> cables = design_cable_lengths(r);
  std::vector<ManeuverMetrics> per_cable;
  if (r.robust_cable_m) {
    for (double cable : cables) {
      per_cable.push_back(evaluate_plan_at_cable(r, result.plan, r.model, cable));
    }
    RobustSummary s;
    s.cable_lengths_m = cables;
    for (const ManeuverMetrics& m : per_cable) {
      s.worst_residual_fraction_pct =
          std::max(s.worst_residual_fraction_pct, m.max_residual_fraction_pct());
      s.worst_residual_cost_rad_s = std::max(s.worst_residual_cost_rad_s, m.residual_cost_rad_s);
    }
    result.robust = s;
  } else {
    per_cable = {result.metrics_model};
  }
  if (r.objective == Objective::min_time) {
    for (std::size_t c = 0; c < cables.size(); ++c) {
      for (std::string& v : tolerance_violations(r, per_cable[c], cables[c])) {
        result.solver.violations.push_back(std::move(v));
      }
    }
    if (result.duration_s > time_horizon_s(r) * (1.0 + 1e-12)) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "duration: %.3f s > %s %.3f s", result.duration_s,
                    r.max_duration_s ? "max_duration" : "the time horizon", time_horizon_s(r));
      result.solver.violations.emplace_back(buf);
    }
    result.solver.feasible = result.solver.violations.empty();
  }
  result.commands = sample_commands(result.plan, r.sample_hz);
  result.solver.evaluations = search.evaluations();
  result.solver.cancelled = search.cancelled();
  if (search.cancelled()) result.solver.stop_reason = "cancelled by the caller";
  result.solver.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace swingfree
