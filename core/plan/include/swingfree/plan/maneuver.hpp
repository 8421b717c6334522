// A maneuver request (move the crane from one joint configuration to another, swing-free) and the
// plan that answers it: one bang-coast-bang command per moving axis. SI units and radians.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/request_issue.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {

// What the optimizer minimizes.
enum class Objective {
  residual,  // the seed paper's: the residual cost Γ, with every axis' tf <= max_duration
  min_time,  // the duration, subject to residual fraction and final joint error tolerances
};

// Whether commanded rates may drive the servos into saturation.
enum class Saturation {
  allowed,  // the paper's Method 2: any commanded rate
  avoid,    // the paper's Method 1: commanded peak rates stay below the linear-range speed
};

// Method 1's linear-range speed as a fraction of the saturated joint speed. The servo needs
// voltage headroom beyond the steady state to accelerate the motor and to hold the integral
// path, so a command at 100 % would still saturate; 0.9 admits the paper's Method 1 slew peak of
// ~12 deg/s (13.5 deg/s saturated).
inline constexpr double kLinearRangeFraction = 0.9;

// A cable-length interval (m) the payload's real cable length lies in.
struct CableInterval {
  double lo_m{0.0};
  double hi_m{0.0};
};

struct ManeuverRequest {
  StartConfiguration start{};  // measured joints at rest at t = 0
  StartConfiguration end{};    // where the joints must end
  CraneModel model{paper_servo_model()};  // the model the optimizer simulates
  Objective objective{Objective::residual};
  Saturation saturation{Saturation::allowed};
  double max_duration_s{4.7};          // bound on every axis' command end tf
  double residual_tolerance_pct{1.0};  // residual swing fraction allowed (min_time, settle time)
  double position_tolerance_rad{deg_to_rad(0.1)};  // final slew/luff error allowed
  double cable_tolerance_m{0.002};                 // final cable-length error allowed
  // Robust option: optimize the worst case over cable lengths lo, mid and hi. The start cable
  // length is replaced by each of them; the end length keeps the requested hoist distance.
  std::optional<CableInterval> robust_cable_m{};
  double sample_hz{100.0};  // rate of the metrics' samples and of the reported command history
};

// One axis of a plan. `profile.distance` is the commanded distance, which may differ from the
// requested one (end - start) so that a servo joint ends where asked.
struct AxisManeuver {
  bool active{false};  // false: the axis gets no command
  BangCoastBang profile{};
  double requested_distance{0.0};  // rad (slew, luff) or m (hoist)
};

struct ManeuverPlan {
  std::array<AxisManeuver, kAxisCount> axis{};  // indexed by Axis
  const AxisManeuver& of(Axis a) const { return axis[static_cast<int>(a)]; }
  AxisManeuver& of(Axis a) { return axis[static_cast<int>(a)]; }
  // The latest command end tf over the active axes, s.
  double duration_s() const;
  // The plan as joint-rate commands (inactive axes empty).
  JointCommands commands() const;
};

// Joint value of an axis in a configuration: rad (slew, luff) or m (hoist).
double joint_value(const StartConfiguration& c, Axis a);
// Whether the request moves an axis: end differs from start.
bool axis_moves(const ManeuverRequest& r, Axis a);

// The fastest commanded joint speed the request admits on an axis moving `distance` (sign gives
// the direction): the saturated speed, times kLinearRangeFraction under Saturation::avoid; +inf
// for ideal actuators with saturation allowed.
double speed_limit(const ManeuverRequest& r, Axis a, double distance);

// The shortest duration any plan can have: max over moving axes of |distance| / speed_limit.
double kinematic_lower_bound_s(const ManeuverRequest& r);

// The issue's reference bound for swing-free maneuvers: max over moving axes of |distance| /
// saturated speed + half a pendulum period (at the longer of the start and end cable lengths).
double swing_free_reference_bound_s(const ManeuverRequest& r);

// Every problem with a request; empty when it can be optimized.
std::vector<RequestIssue> validate(const ManeuverRequest& r);

}  // namespace swingfree
