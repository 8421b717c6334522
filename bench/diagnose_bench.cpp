// The speed target: a diagnosis of 6 runs x 15 s against the whole effect library (all
// three axes commanded, so every actuator candidate is fitted on every axis) in at most 60 s.
// The runs come from the servo model with the slew saturating at 7 V, sensor noise 0.02 deg and
// encoder quantization 0.01 deg.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

constexpr double kSampleHz = 100.0;
constexpr double kRunDuration_s = 15.0;

// A run log: every axis moves once (bang-coast-bang), logged at 100 Hz with quantized joints and
// noisy swing, the commands as the log records them (one knot per sample).
MeasuredRun bench_run(const CraneModel& truth, int index, std::mt19937& rng) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  const double sign = index % 2 ? -1.0 : 1.0;
  const RateProfile profiles[kAxisCount] = {
      BangCoastBang{1.0, 1.2, uniform(3.5, 5.0), sign * deg_to_rad(uniform(30.0, 45.0))}.to_rate_profile(),
      BangCoastBang{0.8, 0.8, uniform(3.0, 4.0), -sign * deg_to_rad(uniform(8.0, 15.0))}.to_rate_profile(),
      BangCoastBang{0.8, 0.8, uniform(3.0, 4.0), sign * uniform(0.05, 0.15)}.to_rate_profile()};
  const std::size_t n = static_cast<std::size_t>(kRunDuration_s * kSampleHz) + 1;
  MeasuredRun run;
  run.name = "bench-" + std::to_string(index);
  run.sample_hz = kSampleHz;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = k / kSampleHz;
  for (int a = 0; a < kAxisCount; ++a) {
    std::vector<double> r(n);
    for (std::size_t k = 0; k < n; ++k) r[k] = profiles[a].rate_at(t[k]);
    run.commands.axis[a] = RateProfile(t, r);
  }
  const StartConfiguration start{deg_to_rad(uniform(-20.0, 20.0)), deg_to_rad(uniform(40.0, 55.0)),
                                 uniform(0.9, 1.2)};
  SimulationOptions options;
  options.sample_hz = kSampleHz;
  options.duration_s = kRunDuration_s;
  const RunLog log = simulate_run(truth, run.commands, start, options);
  std::normal_distribution<double> noise(0.0, deg_to_rad(0.02));
  const double q = deg_to_rad(0.01);
  for (const Sample& s : log.samples) {
    for (int a = 0; a < kAxisCount; ++a) {
      const double quantum = a == 2 ? 1e-4 : q;
      run.joint[a].push_back(std::round(s.joint[a] / quantum) * quantum);
    }
    run.swing_tangential_rad.push_back(s.swing_tangential_rad + noise(rng));
    run.swing_radial_rad.push_back(s.swing_radial_rad + noise(rng));
  }
  run.start = {run.joint[0][0], run.joint[1][0], run.joint[2][0]};
  return run;
}

void BM_DiagnoseSixRuns(benchmark::State& state) {
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  truth.actuators.of(Axis::slew).v_max_V = 7.0;
  truth.actuators.of(Axis::slew).v_min_V = -7.0;
  std::mt19937 rng(7);
  std::vector<MeasuredRun> runs;
  for (int i = 0; i < 6; ++i) runs.push_back(bench_run(truth, i, rng));
  std::size_t candidates = 0;
  for (auto _ : state) {
    const DiagnosisReport r = diagnose(nominal, runs);
    candidates = r.candidates.size();
    benchmark::DoNotOptimize(r.heldout_rms_after_rad);
  }
  state.counters["candidates"] = static_cast<double>(candidates);
}
BENCHMARK(BM_DiagnoseSixRuns)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace swingfree
