// A run driven live: joint-rate commands held piecewise constant, chunk by chunk, each chunk
// continuing from where the previous one left the crane (servos, payload and effects included).
// It runs simulate()'s own integrator, so a run driven in chunks gives the bits of simulate() on
// the same piecewise-constant command history.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree {

namespace detail {
class ResumableRun;
class SensorStage;
}  // namespace detail

// Rates held over samples [k0, k1) of a run: slew and luff in rad/s, hoist in m/s.
struct HeldRates {
  std::size_t k0, k1;
  std::array<double, kAxisCount> rate;
};

// Held rates as commands: two knots per piece, so that neighbours meet in a jump, exactly as a
// command CSV with one row at each end of each piece spells them.
JointCommands held_rate_commands(std::span<const HeldRates> pieces, double sample_hz);

class SimulationStepper {
 public:
  // Rates per axis: slew and luff in rad/s, hoist in m/s. Throws std::invalid_argument on a
  // sample rate or step bound that is not > 0 (callers validate user input).
  SimulationStepper(const CraneModel& model, const StartConfiguration& start, double sample_hz,
                    double max_step_s = SimulationOptions{}.max_step_s);
  ~SimulationStepper();
  SimulationStepper(const SimulationStepper&) = delete;
  SimulationStepper& operator=(const SimulationStepper&) = delete;

  // Holds `rates` for n_samples sample intervals from the time reached. Delivers the n_samples
  // samples from the reached one (whose commanded rate is now known) to the one before the new
  // end; that end is delivered by the next advance. Once diverged, it stays diverged.
  SimulationStatus advance(const std::array<double, kAxisCount>& rates, std::size_t n_samples,
                           SampleSink& sink);

  // The crane at the reached time, no later command known (zero, as after a run's last knot);
  // the swing as integrated, without the model's sensor effects.
  Sample current() const;
  std::size_t sample_index() const;
  double sample_hz() const { return sample_hz_; }
  double t_s() const { return static_cast<double>(sample_index()) / sample_hz_; }

 private:
  JointCommands commands() const { return held_rate_commands(pieces_, sample_hz_); }

  // Forwards to the sink of the advance in progress, so the sensor stage can persist.
  class Relay final : public SampleSink {
   public:
    bool on_sample(const Sample& sample) override { return target->on_sample(sample); }
    SampleSink* target{nullptr};
  };

  std::unique_ptr<CraneModel> model_;  // a stable address: the run and sensor stage refer to it
  double sample_hz_;
  double max_delay_s_{0.0};            // the longest transport delay of an axis
  std::unique_ptr<detail::ResumableRun> run_;
  Relay relay_;
  std::unique_ptr<detail::SensorStage> sensor_;  // only with sensor effects
  std::vector<HeldRates> pieces_;  // the commands a transport delay still sees
};

}  // namespace swingfree
