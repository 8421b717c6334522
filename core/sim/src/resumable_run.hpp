// A run's integration that can stop at a sample and go on later (private to the core). The one
// integrator of simulator.cpp behind it: simulate() runs it in one go, SimulationStepper in chunks.
#pragma once

#include <cstddef>
#include <memory>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::detail {

// How long before a step its integration looks back at the commands: where a servo's command
// asked for more than its saturated speed within it, the servos are sub-stepped finer
// (simulator.cpp, kSaturatingRefinement).
inline constexpr double kSaturationAftermath_s = 0.03;

class ResumableRun {
 public:
  virtual ~ResumableRun() = default;
  // A copy at the reached sample, to go on independently.
  virtual std::unique_ptr<ResumableRun> clone() const = 0;
  // The sample the run has reached (0 at the start).
  virtual std::size_t sample_index() const = 0;
  // The sample at the reached time under `commands` (which must cover that time).
  virtual Sample current(const JointCommands& commands) const = 0;
  // Integrates on to sample k_end under `commands`, which must agree with the commands of earlier
  // calls up to the reached time and over kSaturationAftermath_s before it; delivers the samples
  // after the reached one and before k_end, and k_end itself if deliver_end.
  virtual SimulationStatus step_to(const JointCommands& commands, std::size_t k_end,
                                   bool deliver_end, SampleSink& sink) = 0;
};

// The model must outlive the run.
std::unique_ptr<ResumableRun> make_resumable_run(const CraneModel& model,
                                                 const StartConfiguration& start,
                                                 double sample_hz, double max_step_s);

}  // namespace swingfree::detail
