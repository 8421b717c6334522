// The payload stage on its own: the payload driven by a given (e.g. measured) joint motion
// instead of by the actuators. Used to tell payload effects from actuator effects.
#pragma once

#include <array>
#include <vector>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree {

// Joint positions sampled at t = k / sample_hz: slew and luff in rad, cable length in m.
struct JointPath {
  double sample_hz{100.0};
  std::array<std::vector<double>, kAxisCount> position{};  // indexed by Axis, equal lengths >= 2
};

// The payload driven by the joint path. Between samples the joints follow the natural cubic
// spline through the positions (rates and accelerations are its derivatives; noisy positions
// should be smoothed first: differentiating twice amplifies noise). The payload starts at rest
// (plus the model's initial swing); the model's payload and sensor effects apply, its actuator
// effects do not. Samples carry the path's positions and spline rates, and zero commands.
SimulationStatus replay_payload(const CraneModel& model, const JointPath& path, SampleSink& sink);

}  // namespace swingfree
