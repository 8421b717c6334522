// Measured runs made with the project's simulator: seeded random bang-coast-bang maneuvers (some
// with a reversal), flown on a "true" model, logged at 100 Hz with encoder quantization on the
// joints and Gaussian noise on the swing, as a real crane's logs would be.
#pragma once

#include <cstdint>
#include <vector>

#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree::testing {

struct SyntheticSpec {
  int runs{4};
  std::uint32_t seed{1};
  double swing_noise_deg{0.02};  // standard deviation
  double joint_quantum_deg{0.01};
  double cable_quantum_m{1e-4};
  double sample_hz{100.0};
  double residual_s{4.0};  // logged time after the last command
  bool move_luff{true};
  bool move_hoist{false};
};

// The maneuvers of a spec: commands sampled at the log rate (the run-log convention) and starts.
struct SyntheticManeuver {
  JointCommands commands;
  StartConfiguration start;
};
std::vector<SyntheticManeuver> synthetic_maneuvers(const SyntheticSpec& spec);

// The maneuvers of the spec flown on `truth` and logged with the spec's noise.
std::vector<MeasuredRun> synthetic_runs(const CraneModel& truth, const SyntheticSpec& spec);

}  // namespace swingfree::testing
