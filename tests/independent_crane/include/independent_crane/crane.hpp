// The crane an independent engine flies to make test data for the diagnosis: the parameters of a
// swingfree model (geometry, servos and every effect of its library, read as plain values) plus
// mechanisms the library does not model. Nothing of the core's simulation is used: the engine
// (engine.hpp) has its own formulation, drive chain, integrator and step.
#pragma once

#include "swingfree/sim/crane_model.hpp"

namespace independent_crane {

// An elastic boom tip: the tip is a point mass on an isotropic spring about where the rigid boom
// would put it, loaded by the cable tension. Off when frequency_hz is 0.
struct FlexibleBoomTip {
  double frequency_hz{0.0};         // of the unloaded tip on its spring
  double damping_ratio{0.05};
  double load_to_tip_mass{0.5};     // hanging mass / effective tip mass
};

// A hook with a second pendulum: the cable ends at a hook, and the payload hangs from the hook on
// a rigging of fixed length. The swing sensor sees the cable (tip -> hook). Off when the rigging
// length is 0.
struct HookPendulum {
  double rigging_length_m{0.0};
  double payload_to_hook_mass{2.0};
};

struct Crane {
  swingfree::CraneModel model{};  // geometry, actuators and the library's effects
  FlexibleBoomTip boom_tip{};
  HookPendulum hook{};
};

}  // namespace independent_crane
