// Time per simulation of the seed paper's test maneuver (luff 65 -> 35 deg, slew 0 -> 40 deg,
// Table 6 "with actuator dynamics" bang-coast-bang profiles, command end + 4 pendulum periods),
// with the servo and the ideal actuator model at the default step. The streaming variant counts
// samples without storing them (the optimizer's inner loop); simulate_run stores every sample.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {
namespace {

JointCommands paper_maneuver_commands() {
  JointCommands c;
  c.of(Axis::slew) = BangCoastBang{1.73, 2.58, 4.66, deg_to_rad(40.0)}.to_rate_profile();
  c.of(Axis::luff) = BangCoastBang{1.59, 1.28, 3.47, deg_to_rad(-30.0)}.to_rate_profile();
  return c;
}

const StartConfiguration kPaperStart{0.0, deg_to_rad(65.0), 1.0};

// Counts samples and keeps the last swing so that the run cannot be optimized away.
class CountingSink final : public SampleSink {
 public:
  bool on_sample(const Sample& s) override {
    ++count;
    last_swing_rad = s.swing_tangential_rad;
    return true;
  }
  long count{0};
  double last_swing_rad{0.0};
};

CraneModel model_for(std::int64_t servo) { return servo ? paper_servo_model() : paper_ideal_model(); }

SimulationOptions paper_options(const CraneModel& model, const JointCommands& c) {
  SimulationOptions o;
  o.duration_s = default_duration_s(model, c, kPaperStart);
  return o;
}

// Arg 1 = servo model, 0 = ideal actuators.
void BM_SimulateStreaming(benchmark::State& state) {
  const CraneModel model = model_for(state.range(0));
  const JointCommands c = paper_maneuver_commands();
  const SimulationOptions o = paper_options(model, c);
  long samples = 0;
  for (auto _ : state) {
    CountingSink sink;
    benchmark::DoNotOptimize(simulate(model, c, kPaperStart, o, sink));
    benchmark::DoNotOptimize(sink.last_swing_rad);
    samples = sink.count;
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["sim_s"] = o.duration_s;
  state.SetLabel(state.range(0) ? "servo" : "ideal");
}
BENCHMARK(BM_SimulateStreaming)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_SimulateRun(benchmark::State& state) {
  const CraneModel model = model_for(state.range(0));
  const JointCommands c = paper_maneuver_commands();
  const SimulationOptions o = paper_options(model, c);
  for (auto _ : state) {
    RunLog log = simulate_run(model, c, kPaperStart, o);
    benchmark::DoNotOptimize(log.samples.data());
  }
  state.SetLabel(state.range(0) ? "servo" : "ideal");
}
BENCHMARK(BM_SimulateRun)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace swingfree
