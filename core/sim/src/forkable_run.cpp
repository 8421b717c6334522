#include "swingfree/sim/forkable_run.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "resumable_run.hpp"
#include "sensor_stage.hpp"

namespace swingfree {

bool ForkableRun::supports(const CraneModel& model) {
  return !detail::has_sensor_effects(model.effects);
}

ForkableRun::ForkableRun(const CraneModel& model, const StartConfiguration& start,
                         double sample_hz, double max_step_s) {
  if (!(sample_hz > 0.0) || !(max_step_s > 0.0)) {
    throw std::invalid_argument("ForkableRun: sample_hz and max_step_s must be > 0");
  }
  run_ = detail::make_resumable_run(model, start, sample_hz, max_step_s);
}

ForkableRun::ForkableRun(const ForkableRun& other) : run_(other.run_->clone()) {}

ForkableRun::~ForkableRun() = default;

std::size_t ForkableRun::sample_index() const { return run_->sample_index(); }

SimulationStatus ForkableRun::run_to(const JointCommands& commands, std::size_t k_end,
                                     bool deliver_end, SampleSink& sink) {
  if (!sink.on_sample(run_->current(commands))) return SimulationStatus::stopped;
  return run_->step_to(commands, k_end, deliver_end, sink);
}

namespace {

double first_difference_s(const RateProfile& a, const RateProfile& b) {
  const std::vector<double>&ta = a.knot_times_s(), &tb = b.knot_times_s();
  const std::vector<double>&va = a.knot_rates(), &vb = b.knot_rates();
  const std::size_t n = std::min(ta.size(), tb.size());
  std::size_t i = 0;
  while (i < n && ta[i] == tb[i] && va[i] == vb[i]) ++i;
  if (i == ta.size() && i == tb.size()) return HUGE_VAL;
  // Both are zero before their first knots.
  if (i == 0) return std::min(ta.empty() ? HUGE_VAL : ta[0], tb.empty() ? HUGE_VAL : tb[0]);
  // From knot i - 1 on, the pieces are the same line up to the nearer of their ends when both
  // go on with the slope RateProfile computes for them (a coast that only ends later).
  if (i < n) {
    const double span_a = ta[i] - ta[i - 1], span_b = tb[i] - tb[i - 1];
    if (span_a > 0.0 && span_b > 0.0 &&
        (va[i] - va[i - 1]) / span_a == (vb[i] - vb[i - 1]) / span_b) {
      return std::min(ta[i], tb[i]);
    }
  }
  return ta[i - 1];
}

}  // namespace

double first_difference_s(const JointCommands& a, const JointCommands& b) {
  double t = HUGE_VAL;
  for (int k = 0; k < kAxisCount; ++k) t = std::min(t, first_difference_s(a.axis[k], b.axis[k]));
  return t;
}

}  // namespace swingfree
