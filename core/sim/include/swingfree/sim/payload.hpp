// Payload dynamics: a point mass on a rigid, massless cable of prescribed length L(t) hanging from
// the boom tip, a spherical pendulum on a rotating, accelerating pivot. Derivation: docs/physics.md.
//
// Coordinates: the cable unit vector (tip -> payload) in the slewing frame (e_r, e_t, e_z) is
//   w = (sin(radial) cos(tangential), sin(tangential), -cos(radial) cos(tangential)),
// so tangential = asin(u.e_t) and radial = atan2(u.e_r, -u.z), the seed paper's e1 and e2.
#pragma once

#include "swingfree/sim/crane_model.hpp"

namespace swingfree {

// Joint motion at one instant: slew and luff angle (rad), cable length (m), and their first and
// second time derivatives.
struct JointKinematics {
  double slew_rad{0.0}, slew_rate{0.0}, slew_acc{0.0};
  double luff_rad{0.0}, luff_rate{0.0}, luff_acc{0.0};
  double cable_m{0.0}, cable_rate{0.0}, cable_acc{0.0};
};

struct SwingState {
  double tangential_rad{0.0}, radial_rad{0.0};
  double tangential_rate{0.0}, radial_rate{0.0};
};

struct SwingAcceleration {
  double tangential{0.0}, radial{0.0};  // rad/s^2
};

// Swing angular accelerations from the equations of motion projected onto the cable's tangent
// plane (the cable tension drops out).
SwingAcceleration swing_acceleration(const CraneGeometry& geometry, const Effects& effects,
                                     const JointKinematics& joints, const SwingState& swing);

// The direction a payload at rest hangs in: along gravity plus the steady wind, expressed as
// swing angles for a boom slewed to slew_rad.
SwingState rest_swing(const CraneGeometry& geometry, const Effects& effects, double slew_rad);

// Mechanical energy per unit payload mass for a fixed boom tip (kinetic + potential, J/kg):
// a conserved quantity of the free pendulum.
double pendulum_energy_per_kg(const CraneGeometry& geometry, double cable_m, const SwingState& s);

// Small-amplitude pendulum period 2*pi*sqrt(L/g), s.
double pendulum_period_s(const CraneGeometry& geometry, double cable_m);

}  // namespace swingfree
