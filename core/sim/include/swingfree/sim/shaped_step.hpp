// Shaped speed step: a joint-rate command that moves `distance` at `speed` with a two-step rise
// and a two-step fall (levels first_level * speed for first_s and last_level * speed for last_s),
// every change a linear ramp of ramp_s. With both levels 1/2 and both step lengths half a
// pendulum period it is a speed step convolved with the two-impulse zero-vibration shaper: on
// the linear pendulum (docs/linear-model.md) each step's swing is cancelled by its second half,
// whatever the coast, so the move takes distance / speed + T/2 + ramp_s. The optimizer adjusts
// levels and lengths with the nonlinear crane in the loop (docs/optimizer.md).
//
//   rate
//   speed         ___________________
//   level*speed  |                   |___
//            ___|                        |
//          0    first_s                  last_s
#pragma once

#include "swingfree/sim/rate_profile.hpp"

namespace swingfree {

struct ShapedStep {
  double speed{0.0};        // coast rate magnitude: rad/s (slew, luff) or m/s (hoist)
  double first_level{0.5};  // fraction of speed held for first_s
  double first_s{0.0};
  double last_level{0.5};   // fraction of speed held for last_s before the end
  double last_s{0.0};
  double ramp_s{0.0};       // length of every level change
  double distance{0.0};     // commanded travel, signed: rad or m
  // Zero command held after the fall: the servos' position loops finish their creep onto the
  // targets inside the maneuver, before the residual window opens.
  double hold_s{0.0};

  // Start of the fall's first ramp; from the travel: speed * (coast_end - (1 - first_level)
  // first_s + last_level last_s) = |distance|. A step at level 1 is part of the coast: where
  // the coast is shorter than it, it counts one ramp long, which changes nothing of the command
  // and keeps the knots in order (a plain speed step: both levels 1).
  double coast_end_s() const;
  double tf_s() const;  // coast_end_s() + last step + ramp + hold
  // Positive speed, ramps and levels, both level steps at least a ramp long, the fall starting
  // no earlier than the rise ends and no negative hold: the knots are in order and the profile
  // is what the fields say.
  bool valid() const;
  RateProfile to_rate_profile() const;
};

}  // namespace swingfree
