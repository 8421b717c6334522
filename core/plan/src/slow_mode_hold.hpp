// Waiting for the servos' slow mode (docs/optimizer.md, "What the servo model allows"). Under
// `saturation: avoid`, and in a family without drain spikes, a long move that does not come back
// against itself (return_leg.hpp) must give the joint time to creep onto its target before the
// hold window: at zero command only the slow mode drains the servo's integral path error. A
// min_time seed whose joints, from the servo alone (servo_position_errors_rad), would creep
// across that window by more than kHeldCreep tolerances is also tried with a hold (zero command
// after the last axis' end) long enough that they do not, on a grid of kHoldStepPeriods longest
// periods; the solve then tunes it. Beyond kHopelessCreep tolerances only the held seed is
// tried: the solve's small changes of the commanded distance and levels do not drain that much.
#pragma once

#include <optional>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::detail {

inline constexpr double kHeldCreep = 1.0;
inline constexpr double kHopelessCreep = 2.5;
inline constexpr double kHoldStepPeriods = 0.1;

struct SlowModeHold {
  double creep_rad{0.0};         // the plan's largest joint creep across its hold window
  std::optional<double> hold_s;  // the shortest added hold that brings it within kHeldCreep
};

// For a plan on the servo model, its hold growing until the plan ends at horizon_s.
SlowModeHold slow_mode_hold(const ManeuverRequest& r, const ManeuverPlan& plan,
                            double horizon_s);

}  // namespace swingfree::detail
