// Slew and luff pulses that leave the swing at rest in the horizontal plane
// (docs/optimizer.md, "The luff gives the tip radial motion").
//
// On its circle the tip's velocity turns with the slew while the swing keeps its plane
// (slew_pulse_train.hpp): a slew alone must meet four real conditions by its timing only, and
// ends about half a period after the straight line's optimum at 20 degrees. The luff moves the
// tip radially: the tip at z = rho(luff) e^(i slew), rho = pivot offset + boom cos(luff), has the
// velocity v = (rho' + i rho slew') e^(i slew), and the linear pendulum in the plane ends at rest
// when both circular modes  integral v e^(i W t) dt  and  integral v e^(-i W t) dt  vanish
// (W = sqrt(g / L)). A slew alone gets a luff excursion (raised a little, lowered again) for
// that; a luff that travels uses its own pulses' timing. Full-speed pulses with instantaneous
// edges; the mode integrals are in closed form on every segment between edges (cos and sin of
// a linearly moving luff written as exponentials). The tip's height and the cable's change are
// left out: the min_time polish on the full model takes them in.
#pragma once

#include <optional>
#include <vector>

#include "swingfree/plan/slew_pulse_train.hpp"

namespace swingfree {

struct SlewLuffSetup {
  double slew_travel_rad{0.0};  // the plan of a negative slew is its mirror image: the same
  double slew_speed_rad_s{0.0};
  double luff_start_rad{0.0};
  double luff_travel_rad{0.0};  // zero: the luff goes out and back (an excursion)
  double luff_speed_rad_s{0.0};
  double max_excursion_rad{0.0};  // how far a luff that does not travel may rise
  double boom_length_m{0.0};
  double pivot_offset_m{0.0};
  double cable_m{1.0};
  double gravity_mps2{9.81};
};

// Pulses from t = 0: the slew's (at its speed, in the direction of its travel) and the luff's.
// A travelling luff's pulses all go its way; an excursion's first raises the boom (the tip moves
// towards the slew axis) and its second lowers it by as much.
struct SlewLuffPulses {
  std::vector<SlewPulse> slew;
  std::vector<SlewPulse> luff;
};

// The luff pulse k's direction: +1 raises the boom.
double luff_pulse_sign(const SlewLuffSetup& setup, int k);

// The shortest such plan found from the straight line's speed-limited optimum of each axis
// (reference_duration.hpp) as first guesses that turns both axes by their travel and leaves the
// linear pendulum at rest, an excursion within max_excursion_rad. A luff alone moves the tip on
// a line through the slew axis, at a speed that changes with sin(luff): one mode's two real
// conditions. Empty where the search finds none (or neither axis moves).
std::optional<SlewLuffPulses> slew_luff_pulses(const SlewLuffSetup& setup);

// The residual of such a plan on the linear model, in units of one speed step's kick at the start
// (the slew's, or a luff alone's): the larger of the two circular modes' magnitudes over
// (tip speed / W).
double slew_luff_residual(const SlewLuffSetup& setup, const SlewLuffPulses& plan);

}  // namespace swingfree
