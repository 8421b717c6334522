// Wall time and cost evaluations of one optimization of the seed paper's test maneuver (slew
// 0 -> 40 deg, luff 65 -> 35 deg, 1 m cable) on the servo model with saturation allowed:
// BM_OptimizeResidual (the paper's problem, bang-coast-bang, max_duration 4.7 s) and
// BM_OptimizeMinTime (default options: both min_time families, no max_duration). Each iteration
// is a full optimize() call. BM_MinTimeOverBounds: min_time in the bang-coast-bang basis from
// the nine max_duration values of docs/optimizer.md's table (argument: max_duration in 10 ms),
// kept out of the `Optimize` filter because it takes ~8 s. BM_ReferenceDuration: the paper
// case's reference_duration_s (the speed-limited optimum of each axis), and
// BM_SpeedLimitedOptimum one optimum of an 8 s travel on a 1 m cable. The workspace sweep is
// workspace_sweep.cpp.
#include <benchmark/benchmark.h>

#include <optional>

#include "swingfree/plan/optimizer.hpp"
#include "swingfree/plan/reference_duration.hpp"

namespace swingfree {
namespace {

ManeuverRequest paper_request(Objective objective, std::optional<double> max_duration_s,
                              std::optional<Basis> basis) {
  ManeuverRequest r;
  r.start = {0.0, deg_to_rad(65.0), 1.0};
  r.end = {deg_to_rad(40.0), deg_to_rad(35.0), 1.0};
  r.model = paper_servo_model();
  r.objective = objective;
  r.basis = basis;
  r.saturation = Saturation::allowed;
  r.max_duration_s = max_duration_s;
  return r;
}

void run(benchmark::State& state, const ManeuverRequest& r) {
  ManeuverResult res;
  for (auto _ : state) {
    res = optimize(r);
    // The whole result: DoNotOptimize on a lone double lets GCC clobber it (it read back 0).
    benchmark::DoNotOptimize(res);
  }
  state.counters["evaluations"] = res.solver.evaluations;
  state.counters["residual_pct"] = res.metrics_servo.max_residual_fraction_pct();
  state.counters["duration_s"] = res.duration_s;
  state.counters["feasible"] = res.solver.feasible;
}

void BM_OptimizeResidual(benchmark::State& state) {
  run(state, paper_request(Objective::residual, 4.7, Basis::bang_coast_bang));
}
void BM_OptimizeMinTime(benchmark::State& state) {
  run(state, paper_request(Objective::min_time, std::nullopt, std::nullopt));
}
void BM_MinTimeOverBounds(benchmark::State& state) {
  run(state, paper_request(Objective::min_time, static_cast<double>(state.range(0)) / 100.0,
                           Basis::bang_coast_bang));
}

void BM_ReferenceDuration(benchmark::State& state) {
  const ManeuverRequest r = paper_request(Objective::min_time, std::nullopt, std::nullopt);
  double reference_s = 0.0;
  for (auto _ : state) {
    reference_s = reference_duration_s(r);
    benchmark::DoNotOptimize(reference_s);
  }
  state.counters["reference_s"] = reference_s;
}
void BM_SpeedLimitedOptimum(benchmark::State& state) {
  SpeedLimitedOptimum opt;
  for (auto _ : state) {
    opt = speed_limited_optimum(8.0, CableRamp{1.0, 1.0, 0.0}, 9.81);
    benchmark::DoNotOptimize(opt);
  }
  state.counters["duration_s"] = opt.duration_s;
}

BENCHMARK(BM_ReferenceDuration)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SpeedLimitedOptimum)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OptimizeResidual)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_OptimizeMinTime)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_MinTimeOverBounds)
    ->ArgsProduct({{470, 480, 490, 495, 500, 505, 510, 520, 550}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace swingfree
