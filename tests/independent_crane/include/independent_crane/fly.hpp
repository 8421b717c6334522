// Flying the independent crane: joint-rate commands from a start at rest, integrated by the
// engine's own Runge-Kutta (3/8 rule) at a fixed 0.8 ms step that is not a divisor of any log
// interval and ignores the commands' knots, and logged by a SensorModel between the steps.
#pragma once

#include <string>

#include "independent_crane/crane.hpp"
#include "independent_crane/sensor.hpp"
#include "swingfree/diagnose/diagnosis_run.hpp"

namespace independent_crane {

// The integrator's step, s.
inline constexpr double kStep_s = 0.0008;

// The run: the crane driven by `commands` (linear between knots, zero outside) from `start` (the
// joints at rest, servos in their rest state with the smallest integral offset, the load hanging
// still), for duration_s, logged at sensor.sample_hz. The logged commands are the commands read
// at the row times. Throws std::runtime_error if the integration diverges.
swingfree::MeasuredRun fly(const Crane& crane, const swingfree::JointCommands& commands,
                           const swingfree::StartConfiguration& start, double duration_s,
                           const SensorModel& sensor, const std::string& name = "independent");

}  // namespace independent_crane
