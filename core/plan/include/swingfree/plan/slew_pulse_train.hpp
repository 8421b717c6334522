// The shortest swing-free slew of a pendulum in the plane: full-speed pulses of the slew whose
// boom tip moves on its circle (docs/optimizer.md, "The swing does not turn with the boom").
//
// The speed-limited optimum of reference_duration.hpp treats the tip's path as a straight line.
// On the circle the tip's velocity turns with the slew while a swing, once excited, keeps its
// plane: a swing excited tangentially at the start is partly radial by the end, and the stop's
// tangential kick cannot cancel it. The linear pendulum in the horizontal plane leaves no
// residual swing only when the tip's velocity v(t) = R w(t) i e^(i theta(t)) (plane as complex
// numbers) satisfies both  integral w(t) e^(i (theta(t) - W t)) dt = 0  and
// integral w(t) e^(i (theta(t) + W t)) dt = 0  (W = sqrt(g / L)): four real conditions, where the
// straight line has two. The tip radius R drops out, so a fixed-luff slew on a fixed cable depends
// only on the travel, the speed and the period.
#pragma once

#include <optional>
#include <vector>

namespace swingfree {

struct SlewPulse {
  double start_s{0.0};
  double end_s{0.0};
};

// The shortest train of three full-speed pulses (rate 0 or speed_rad_s, instantaneous edges) that
// slews |travel_rad| and leaves the planar linear pendulum on a fixed cable at rest, starting at
// t = 0. Empty where the search finds none. The train of a negative travel is the same.
std::optional<std::vector<SlewPulse>> slew_pulse_train(double travel_rad, double speed_rad_s,
                                                       double cable_m, double gravity_mps2);

// The planar linear pendulum's residual of a pulse train in units of one speed step's kick: the
// larger of the two circular modes' magnitudes |integral w e^(i (theta -+ W t)) dt| / (speed / W).
double slew_pulse_residual(const std::vector<SlewPulse>& pulses, double speed_rad_s,
                           double cable_m, double gravity_mps2);

}  // namespace swingfree
