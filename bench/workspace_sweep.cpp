// `workspace_sweep`: min_time over a seeded random sample of the crane's workspace, with the
// default options (the optimizer's own time horizon) in one basis, on the paper's servo model.
// Prints per maneuver kind, per saturation mode and overall: the share that meets the
// tolerances, the shares that do within Y (duration_yardstick_s) and within
// Y2 = max(D + 0.4 T, D/2 + 0.6 T), duration over the reference (reference_duration_s) and over
// the yardstick Y (duration_yardstick_s) at p50 / p95 / max, CPU time per maneuver and
// evaluations. The tables in docs/optimizer.md come from `scripts/sweep.sh`. Built beside the
// tests, SWEEP_ENGINE=1 also flies every feasible plan on the independent engine of the tests
// (tests/independent_crane) and prints how many meet the same tolerances there.
//
//   workspace_sweep [COUNT [SEED [BASIS]]]   (defaults 200, 1 and the default basis; one line
//                                             per maneuver on stderr; SWEEP_ONLY=KIND, e.g.
//                                             "slew only", optimizes that kind alone,
//                                             SWEEP_SATURATION=avoid or allowed that mode,
//                                             SWEEP_INDEX=N maneuver N alone)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "swingfree/plan/optimizer.hpp"
#include "swingfree/plan/plan_evaluation.hpp"
#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/sim/units.hpp"

#ifdef SWINGFREE_SWEEP_ENGINE
#include "independent_crane/flown_metrics.hpp"
#endif

namespace {

using namespace swingfree;

// The kinds of maneuver the sweep draws in turn; each covers part of the workspace.
enum Kind { kAllAxes, kSlewOnly, kLuffOnly, kHoistOnly, kSmall, kSlewAndLuff, kKinds };
const char* kKindNames[kKinds] = {"three axes", "slew only", "luff only",
                                  "hoist only", "small (1-3 deg)", "slew + luff"};

// As the request JSON spells it, and SWEEP_SATURATION takes it.
const char* saturation_name(Saturation s) { return s == Saturation::avoid ? "avoid" : "allowed"; }

struct Outcome {
  Kind kind;
  Saturation saturation;
  bool feasible;
  bool within_y;
  bool within_y2;
  double to_reference;  // duration / reference_duration_s
  double to_yardstick;  // duration / duration_yardstick_s
  double cpu_s;
  int evaluations;
};

// Slew up to +-180 deg, luff 15-80 deg, cable 0.5-1.5 m, both directions of each.
ManeuverRequest draw(Kind kind, Saturation saturation, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto span = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const auto sign = [&] { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  const double slew0 = span(-180.0, 180.0), luff0 = span(15.0, 80.0), cable0 = span(0.5, 1.5);
  double slew1 = slew0, luff1 = luff0, cable1 = cable0;
  switch (kind) {
    case kAllAxes:
      slew1 = slew0 + span(-180.0, 180.0);
      luff1 = span(15.0, 80.0);
      cable1 = span(0.5, 1.5);
      break;
    case kSlewOnly: slew1 = slew0 + span(-180.0, 180.0); break;
    case kLuffOnly: luff1 = span(15.0, 80.0); break;
    case kHoistOnly: cable1 = span(0.5, 1.5); break;
    case kSmall:
      slew1 = slew0 + sign() * span(1.0, 3.0);
      if (unit(rng) < 0.5) luff1 = std::clamp(luff0 + sign() * span(1.0, 3.0), 15.0, 80.0);
      break;
    case kSlewAndLuff:
      slew1 = slew0 + span(-180.0, 180.0);
      luff1 = span(15.0, 80.0);
      break;
    case kKinds: break;
  }
  ManeuverRequest r;
  r.saturation = saturation;
  r.start = {deg_to_rad(slew0), deg_to_rad(luff0), cable0};
  r.end = {deg_to_rad(slew1), deg_to_rad(luff1), cable1};
  return r;
}

// A feasible plan flown on the independent engine: its residual there and its worst held joint,
// and whether it meets the request's tolerances there too.
struct EngineFlight {
  bool meets{false};
  double residual_of_peak_pct{0.0};
  double held_slew_deg{0.0}, held_luff_deg{0.0};
};

std::optional<EngineFlight> fly_on_engine([[maybe_unused]] const ManeuverRequest& r,
                                          [[maybe_unused]] const ManeuverPlan& plan) {
#ifdef SWINGFREE_SWEEP_ENGINE
  const ManeuverMetrics m =
      independent_crane::metrics_on_engine(independent_crane::Crane{r.model}, r, plan);
  return EngineFlight{m.completed && tolerance_violations(r, m, r.start.cable_m).empty(),
                      m.residual_of_peak_pct, rad_to_deg(m.held_joint_error[0]),
                      rad_to_deg(m.held_joint_error[1])};
#else
  return std::nullopt;
#endif
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

template <typename Selected>
void print_row(const char* name, const std::vector<Outcome>& all, Selected selected) {
  std::vector<double> to_reference, to_yardstick, cpu;
  int feasible = 0, within_y = 0, within_y2 = 0, count = 0;
  long evaluations = 0;
  for (const Outcome& o : all) {
    if (!selected(o)) continue;
    ++count;
    feasible += o.feasible ? 1 : 0;
    within_y += o.feasible && o.within_y ? 1 : 0;
    within_y2 += o.feasible && o.within_y2 ? 1 : 0;
    to_reference.push_back(o.to_reference);
    to_yardstick.push_back(o.to_yardstick);
    cpu.push_back(o.cpu_s);
    evaluations += o.evaluations;
  }
  if (count == 0) return;
  std::printf("| %s | %d | %.0f %% | %.0f %% | %.0f %% | %.3f | %.3f | %.3f | %.3f | %.3f | "
              "%.2f | %.2f | %.2f | %.0f |\n",
              name, count, 100.0 * feasible / count, 100.0 * within_y / count,
              100.0 * within_y2 / count,
              percentile(to_reference, 0.5), percentile(to_reference, 0.95),
              percentile(to_reference, 1.0), percentile(to_yardstick, 0.5),
              percentile(to_yardstick, 0.95), percentile(cpu, 0.5), percentile(cpu, 0.95),
              percentile(cpu, 1.0), static_cast<double>(evaluations) / count);
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 200;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  std::optional<Basis> basis;
  if (argc > 3) {
    for (Basis b : {Basis::piecewise_linear, Basis::shaped_step, Basis::bang_coast_bang}) {
      if (std::string(argv[3]) == basis_name(b)) basis = b;
    }
  }
  if (count <= 0 || (argc > 3 && !basis)) {
    std::fprintf(stderr, "usage: workspace_sweep [COUNT [SEED [piecewise_linear|shaped_step|"
                         "bang_coast_bang]]]\n");
    return 2;
  }
  // SWEEP_ONLY=NAME optimizes only the maneuvers of the kind NAME, SWEEP_SATURATION=MODE only
  // those of that saturation mode (the others are drawn and skipped, so each maneuver is the
  // one the whole sweep has); SWEEP_INDEX=N only maneuver N.
  const char* only = std::getenv("SWEEP_ONLY");
  const char* only_index = std::getenv("SWEEP_INDEX");
  const char* only_saturation = std::getenv("SWEEP_SATURATION");
  const char* engine = std::getenv("SWEEP_ENGINE");
  const bool on_engine = engine != nullptr && std::string(engine) == "1";
  int flown = 0, met_there = 0;
  double worst_there_pct = 0.0;
  std::mt19937 rng(seed);
  std::vector<Outcome> outcomes;
  for (int i = 0; i < count; ++i) {
    const Kind kind = static_cast<Kind>(i % kKinds);
    // Every fourth maneuver of a kind avoids saturation (the paper's Method 1).
    const Saturation saturation = (i / kKinds) % 4 == 3 ? Saturation::avoid : Saturation::allowed;
    ManeuverRequest r = draw(kind, saturation, rng);
    if (only != nullptr && std::string(only) != kKindNames[kind]) continue;
    if (only_index != nullptr && std::atoi(only_index) != i) continue;
    if (only_saturation != nullptr &&
        std::string(only_saturation) != saturation_name(saturation)) {
      continue;
    }
    r.basis = basis;
    const std::clock_t c0 = std::clock();
    const ManeuverResult res = optimize(r);
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double to_reference = res.duration_s / res.reference_duration_s;
    const double y2 = second_duration_yardstick_s(r);
    const double y = duration_yardstick_s(r);
    outcomes.push_back({kind, saturation, res.solver.feasible, res.duration_s <= y,
                        res.duration_s <= y2, to_reference, res.duration_s / y, cpu_s,
                        res.solver.evaluations});
    std::fprintf(stderr,
                 "%3d %-15s %-7s (%7.2f %5.2f %4.2f) -> (%7.2f %5.2f %4.2f): %6.3f s, reference "
                 "%6.3f s (ratio %.3f), Y %6.3f s, Y2 %6.3f s, %s, %d evaluations, %.3f s CPU\n",
                 i, kKindNames[kind], saturation_name(saturation),
                 rad_to_deg(r.start.slew_rad), rad_to_deg(r.start.luff_rad), r.start.cable_m,
                 rad_to_deg(r.end.slew_rad), rad_to_deg(r.end.luff_rad), r.end.cable_m,
                 res.duration_s, res.reference_duration_s, to_reference, y, y2,
                 res.solver.feasible ? "feasible"
                                     : ("infeasible: " + res.solver.violations.front()).c_str(),
                 res.solver.evaluations, cpu_s);
    if (on_engine && res.solver.feasible) {
      const std::optional<EngineFlight> there = fly_on_engine(r, res.plan);
      if (!there) {
        std::fprintf(stderr, "SWEEP_ENGINE=1 needs the sweep built with the tests\n");
        return 2;
      }
      ++flown;
      met_there += there->meets ? 1 : 0;
      worst_there_pct = std::max(worst_there_pct, there->residual_of_peak_pct);
      std::fprintf(stderr, "    on the engine: %s, residual %.2f %% (core %.2f %%), held slew %.3f "
                           "deg, luff %.3f deg\n",
                   there->meets ? "meets the tolerances" : "MISSES the tolerances",
                   there->residual_of_peak_pct, res.metrics_servo.residual_of_peak_pct,
                   there->held_slew_deg, there->held_luff_deg);
    }
  }
  std::printf("workspace sweep: %d maneuvers, seed %u, %s, basis %s\n\n", count, seed,
              kSolverVersion, basis ? basis_name(*basis) : "default");
  std::printf("| kind | n | feasible | feasible and <= Y | feasible and <= Y2 | "
              "duration/reference p50 | p95 | max | duration/Y p50 | p95 | CPU s p50 | p95 | max "
              "| evaluations (mean) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < kKinds; ++k) {
    print_row(kKindNames[k], outcomes, [k](const Outcome& o) { return o.kind == k; });
  }
  print_row("saturation allowed", outcomes,
            [](const Outcome& o) { return o.saturation == Saturation::allowed; });
  print_row("saturation avoid", outcomes,
            [](const Outcome& o) { return o.saturation == Saturation::avoid; });
  print_row("**all**", outcomes, [](const Outcome&) { return true; });
  if (on_engine) {
    std::printf("\nflown on the independent engine: %d of %d feasible plans meet the tolerances "
                "there, the largest residual there %.2f %% of the peak\n",
                met_there, flown, worst_there_pct);
  }
  return 0;
}
