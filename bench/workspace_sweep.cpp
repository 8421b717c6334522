// `workspace_sweep`: min_time over a seeded random sample of the crane's workspace, with the
// default options (shaped steps, the optimizer's own time horizon), on the paper's servo model.
// Prints per maneuver kind and overall: the share that meets the tolerances, duration over the
// yardstick Y (duration_yardstick_s) at p50 / p95 / max, CPU time per maneuver and evaluations.
// The table in docs/optimizer.md comes from `scripts/sweep.sh`.
//
//   workspace_sweep [COUNT [SEED]]   (defaults 200 and 1; one line per maneuver on stderr)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "swingfree/plan/optimizer.hpp"
#include "swingfree/sim/units.hpp"

namespace {

using namespace swingfree;

// The kinds of maneuver the sweep draws in turn; each covers part of the workspace.
enum Kind { kAllAxes, kSlewOnly, kLuffOnly, kHoistOnly, kSmall, kSlewAndLuff, kKinds };
const char* kKindNames[kKinds] = {"three axes", "slew only", "luff only",
                                  "hoist only", "small (1-3 deg)", "slew + luff"};

struct Outcome {
  Kind kind;
  bool feasible;
  double ratio;  // duration / yardstick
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

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

void print_row(const char* name, const std::vector<Outcome>& all, int kind) {
  std::vector<double> ratio, cpu;
  int feasible = 0, count = 0;
  long evaluations = 0;
  for (const Outcome& o : all) {
    if (kind >= 0 && o.kind != kind) continue;
    ++count;
    feasible += o.feasible ? 1 : 0;
    ratio.push_back(o.ratio);
    cpu.push_back(o.cpu_s);
    evaluations += o.evaluations;
  }
  if (count == 0) return;
  std::printf("| %s | %d | %.0f %% | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | %.0f |\n", name,
              count, 100.0 * feasible / count, percentile(ratio, 0.5), percentile(ratio, 0.95),
              percentile(ratio, 1.0), percentile(cpu, 0.5), percentile(cpu, 0.95),
              percentile(cpu, 1.0), static_cast<double>(evaluations) / count);
}

}  // namespace

int main(int argc, char** argv) {
  const int count = argc > 1 ? std::atoi(argv[1]) : 200;
  const unsigned seed = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 1u;
  if (count <= 0) {
    std::fprintf(stderr, "usage: workspace_sweep [COUNT [SEED]]\n");
    return 2;
  }
  std::mt19937 rng(seed);
  std::vector<Outcome> outcomes;
  for (int i = 0; i < count; ++i) {
    const Kind kind = static_cast<Kind>(i % kKinds);
    // Every fourth maneuver of a kind avoids saturation (the paper's Method 1).
    const Saturation saturation = (i / kKinds) % 4 == 3 ? Saturation::avoid : Saturation::allowed;
    const ManeuverRequest r = draw(kind, saturation, rng);
    const std::clock_t c0 = std::clock();
    const ManeuverResult res = optimize(r);
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double ratio = res.duration_s / duration_yardstick_s(r);
    outcomes.push_back({kind, res.solver.feasible, ratio, cpu_s, res.solver.evaluations});
    std::fprintf(stderr,
                 "%3d %-15s %-7s (%7.2f %5.2f %4.2f) -> (%7.2f %5.2f %4.2f): %6.3f s, Y %6.3f s, "
                 "ratio %.3f, %s, %d evaluations, %.3f s CPU\n",
                 i, kKindNames[kind], saturation == Saturation::avoid ? "avoid" : "allowed",
                 rad_to_deg(r.start.slew_rad), rad_to_deg(r.start.luff_rad), r.start.cable_m,
                 rad_to_deg(r.end.slew_rad), rad_to_deg(r.end.luff_rad), r.end.cable_m,
                 res.duration_s, duration_yardstick_s(r), ratio,
                 res.solver.feasible ? "feasible"
                                     : ("infeasible: " + res.solver.violations.front()).c_str(),
                 res.solver.evaluations, cpu_s);
  }
  std::printf("workspace sweep: %d maneuvers, seed %u, %s\n\n", count, seed, kSolverVersion);
  std::printf("| kind | n | feasible | duration/Y p50 | p95 | max | CPU s p50 | p95 | max | "
              "evaluations (mean) |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < kKinds; ++k) print_row(kKindNames[k], outcomes, k);
  print_row("**all**", outcomes, -1);
  return 0;
}
