// The return leg (docs/optimizer.md, "What the servo model allows"). Under saturation avoid a
// long slew ends with its servo's position error (command minus joint) beyond the band the servo
// rests in, and at zero command that error drains only on the slow position mode (the slew's
// 0.088 1/s): the joint creeps for tens of seconds. A command that runs against the move drains
// it faster: the joint follows the command at about 0.97 of it, so every degree commanded back
// takes about 0.03 degree off the error, the slow mode draining the rest meanwhile. So such an
// axis overshoots its target and comes back: a forward leg of speed-limited pulses beyond the
// target, then a return leg of pulses against the move, sized on the servo alone so that the
// error ends inside the rest band and the joint on its target.
#pragma once

#include <functional>
#include <optional>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::detail {

// An axis' two legs: joint rad, `forward` signed as the move, `back` > 0 the distance the return
// travels against it.
struct ReturnLegSeed {
  double forward{0.0};
  double back{0.0};
};

// The legs for an axis whose command_for(forward, back) is its rate history. None under
// saturation allowed (drain spikes do it there), for the hoist, without a servo, where the servo
// alone would creep the joint across the hold window (from the command's end plus the longest
// period) by at most kHopelessCreep tolerances (slow_mode_hold.hpp: the search tries such seeds,
// with a hold where needed, and leaves the others out), and where no return shorter than the
// move itself ends the error inside the band.
std::optional<ReturnLegSeed> return_leg_seed(
    const ManeuverRequest& r, Axis a,
    const std::function<RateProfile(double forward, double back)>& command_for);

}  // namespace swingfree::detail
