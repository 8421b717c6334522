#include "swingfree/sim/simulation_stepper.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "resumable_run.hpp"
#include "sensor_stage.hpp"

namespace swingfree {

JointCommands held_rate_commands(std::span<const HeldRates> pieces, double sample_hz) {
  JointCommands out;
  for (int a = 0; a < kAxisCount; ++a) {
    std::vector<double> t, rate;
    t.reserve(2 * pieces.size());
    rate.reserve(2 * pieces.size());
    for (const HeldRates& p : pieces) {
      t.push_back(static_cast<double>(p.k0) / sample_hz);
      t.push_back(static_cast<double>(p.k1) / sample_hz);
      rate.push_back(p.rate[a]);
      rate.push_back(p.rate[a]);
    }
    out.axis[a] = RateProfile(std::move(t), std::move(rate));
  }
  return out;
}

SimulationStepper::SimulationStepper(const CraneModel& model, const StartConfiguration& start,
                                     double sample_hz, double max_step_s)
    : model_(std::make_unique<CraneModel>(model)), sample_hz_(sample_hz) {
  if (!(sample_hz > 0.0) || !(max_step_s > 0.0)) {
    throw std::invalid_argument("SimulationStepper: sample_hz and max_step_s must be > 0");
  }
  for (const AxisEffects& e : model_->effects.axis) {
    max_delay_s_ = std::max(max_delay_s_, e.transport_delay_s);
  }
  run_ = detail::make_resumable_run(*model_, start, sample_hz, max_step_s);
  if (detail::has_sensor_effects(model_->effects)) {
    sensor_ = std::make_unique<detail::SensorStage>(model_->effects, sample_hz, relay_);
  }
}

SimulationStepper::~SimulationStepper() = default;

std::size_t SimulationStepper::sample_index() const { return run_->sample_index(); }

SimulationStatus SimulationStepper::advance(const std::array<double, kAxisCount>& rates,
                                            std::size_t n_samples, SampleSink& sink) {
  const std::size_t k0 = run_->sample_index();
  if (n_samples == 0) return SimulationStatus::completed;
  pieces_.push_back({k0, k0 + n_samples, rates});
  // Pieces over before the reached time minus the longest delay and the integration's look back
  // no step can see any more.
  const double t_seen = static_cast<double>(k0) / sample_hz_ - max_delay_s_ -
                        detail::kSaturationAftermath_s - 1.0 / sample_hz_;
  std::size_t stale = 0;
  while (stale + 1 < pieces_.size() && static_cast<double>(pieces_[stale].k1) / sample_hz_ < t_seen) {
    ++stale;
  }
  pieces_.erase(pieces_.begin(), pieces_.begin() + static_cast<std::ptrdiff_t>(stale));
  const JointCommands commands = this->commands();
  relay_.target = &sink;
  SampleSink& first = sensor_ ? static_cast<SampleSink&>(*sensor_) : relay_;
  if (!first.on_sample(run_->current(commands))) return SimulationStatus::stopped;
  return run_->step_to(commands, k0 + n_samples, false, first);
}

Sample SimulationStepper::current() const { return run_->current(commands()); }

}  // namespace swingfree
