// A run of simulate()'s integrator that can be copied at a sample and continued under commands
// that agree with its own up to that sample. A search's finite-difference trials change a plan
// late as often as early: each may continue a copy of the unchanged plan's run from just before
// its first change instead of flying the whole maneuver again. Continued runs give the bits of
// simulate() on their commands (both take the same steps: every boundary on a sample or a knot).
#pragma once

#include <cstddef>
#include <memory>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree {

namespace detail {
class ResumableRun;
}  // namespace detail

class ForkableRun {
 public:
  // Whether a model's runs can be forked: not with sensor effects, whose stage holds samples
  // on their way to the sink.
  static bool supports(const CraneModel& model);

  // At sample 0, nothing delivered. The model must outlive the run and its copies; it must be
  // supported. Throws std::invalid_argument on a sample rate or step bound that is not > 0.
  ForkableRun(const CraneModel& model, const StartConfiguration& start, double sample_hz,
              double max_step_s = SimulationOptions{}.max_step_s);
  ForkableRun(const ForkableRun& other);
  ForkableRun& operator=(const ForkableRun&) = delete;
  ~ForkableRun();

  // The sample reached and not yet delivered.
  std::size_t sample_index() const;

  // Delivers the reached sample and those after it before k_end (k_end itself as well if
  // deliver_end), integrating under `commands`, which must agree with the commands of earlier
  // calls up to the reached sample. simulate() is one call from 0 to its last sample with
  // deliver_end.
  SimulationStatus run_to(const JointCommands& commands, std::size_t k_end, bool deliver_end,
                          SampleSink& sink);

 private:
  std::unique_ptr<detail::ResumableRun> run_;
};

// The earliest time from which two commands may differ: where the first piece of an axis that is
// not the same in both begins, or, for pieces on one line that end at different knots, where the
// nearer one ends. Infinite for the same commands.
double first_difference_s(const JointCommands& a, const JointCommands& b);

}  // namespace swingfree
