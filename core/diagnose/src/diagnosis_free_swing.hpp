// What a model's own pendulum cannot produce in the free swing after the commands end: a mode the
// model lacks (a second pendulum below the hook, an elastic boom tip) oscillates on in the
// payload-stage remainder there, while a model that has the crane's physics leaves noise only.
#pragma once

#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree::detail {

// Sums of squares of a run's free-swing remainder off the model's mode.
struct FreeSwingRemainder {
  double sse_rad2{0.0};
  std::size_t count{0};
};

// The payload-stage remainder (the model's swing replayed on the measured joints minus the
// measured swing) from 0.5 s after the last command ends, both channels, less its least-squares
// projection on what the model's free swing can be: a constant, a drift, and the model's replayed
// swing of either channel and its rate (any amplitude, phase and small delay of the model's own
// mode). Empty when fewer than 2 s of free swing were logged.
FreeSwingRemainder free_swing_remainder(const CraneModel& model, const MeasuredRun& run);

}  // namespace swingfree::detail
