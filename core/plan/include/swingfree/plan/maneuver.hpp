// A maneuver request (move the crane from one joint configuration to another, swing-free) and the
// plan that answers it: one command per moving axis, a bang-coast-bang profile (the seed paper's
// basis), a shaped speed step or a piecewise-linear rate history. SI units and radians.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/request_issue.hpp"
#include "swingfree/sim/shaped_step.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {

// What the optimizer minimizes.
enum class Objective {
  residual,  // the seed paper's: the residual cost Γ, with every axis' tf <= max_duration
  min_time,  // the duration, subject to the residual swing and held joint error tolerances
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

// The command families of a plan's axis.
enum class Basis {
  bang_coast_bang,  // the seed paper's: one acceleration pulse, coast, one deceleration pulse
  shaped_step,      // a speed step with two-step rise and fall (shaped_step.hpp)
  // A piecewise-linear rate history per axis: trapezoidal pulses at the coast speed, placed as
  // the speed-limited optimum places them (reference_duration.hpp)
  piecewise_linear,
};
const char* basis_name(Basis basis);

// Longest time horizon a request may have, s: bounds the work one request can cause.
inline constexpr double kMaxTimeHorizon_s = 60.0;

struct ManeuverRequest {
  StartConfiguration start{};  // measured joints at rest at t = 0
  StartConfiguration end{};    // where the joints must end
  CraneModel model{paper_servo_model()};  // the model the optimizer simulates
  Objective objective{Objective::min_time};
  Saturation saturation{Saturation::allowed};
  // The command family; without it the objective's own (planned_bases()).
  std::optional<Basis> basis{};
  // Bound on every axis' command end tf; without it the optimizer picks time_horizon_s().
  std::optional<double> max_duration_s{};
  // Residual swing allowed, in % of the larger swing peak during the maneuver (at least 1 deg:
  // below that the allowance stays at this percentage of 1 deg). min_time and settle time.
  double residual_tolerance_pct{1.0};
  double position_tolerance_rad{deg_to_rad(0.1)};  // final slew/luff error allowed
  double cable_tolerance_m{0.002};                 // final cable-length error allowed
  // Robust option: optimize the worst case over cable lengths lo, mid and hi. The start cable
  // length is replaced by each of them; the end length keeps the requested hoist distance.
  std::optional<CableInterval> robust_cable_m{};
  double sample_hz{100.0};  // rate of the metrics' samples and of the reported command history
};

// One axis of a plan. The commanded distance (profile.distance or shaped.distance) may differ
// from the requested one (end - start) so that a servo joint ends where asked.
struct AxisManeuver {
  bool active{false};  // false: the axis gets no command
  Basis basis{Basis::bang_coast_bang};
  BangCoastBang profile{};  // with Basis::bang_coast_bang
  ShapedStep shaped{};      // with Basis::shaped_step
  RateProfile knots{};      // with Basis::piecewise_linear: rad/s or m/s, ending at tf at zero
  double requested_distance{0.0};  // rad (slew, luff) or m (hoist)

  double tf_s() const;
  double commanded_distance() const;
  RateProfile to_rate_profile() const;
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

// The families a request is planned in, in the order tried: the one asked for; else
// bang-coast-bang for the residual objective (the seed paper's problem) and for min_time
// speed-limited pulses, then shaped steps, the shortest feasible plan winning.
std::vector<Basis> planned_bases(const ManeuverRequest& r);

// Joint value of an axis in a configuration: rad (slew, luff) or m (hoist).
double joint_value(const StartConfiguration& c, Axis a);
// What the request moves an axis by: end - start (rad or m).
double requested_distance(const ManeuverRequest& r, Axis a);
// Whether the request moves an axis: end differs from start.
bool axis_moves(const ManeuverRequest& r, Axis a);

// The fastest commanded joint speed the request admits on an axis moving `distance` (sign gives
// the direction): the saturated speed, times kLinearRangeFraction under Saturation::avoid; +inf
// for ideal actuators with saturation allowed.
double speed_limit(const ManeuverRequest& r, Axis a, double distance);

// The speed the yardsticks measure travel at (duration_yardstick_s, reference_duration_s): the
// saturated joint speed in the direction of `distance`, kLinearRangeFraction of it under
// Saturation::avoid, for ideal actuators too; joint units per s.
double yardstick_speed(const ManeuverRequest& r, Axis a, double distance);

// D of the yardsticks: the slowest moving axis' |distance| / yardstick_speed, s.
double yardstick_travel_s(const ManeuverRequest& r);

// The shortest duration any plan can have: max over moving axes of |distance| / speed_limit.
double kinematic_lower_bound_s(const ManeuverRequest& r);

// Pendulum period at the longest cable length of the maneuver, s: the slowest swing.
double longest_period_s(const ManeuverRequest& r);

// The yardstick of a swing-free maneuver's duration (docs/optimizer.md): with D the slowest
// axis' travel at its speed limit in its direction (the linear-range speed under
// Saturation::avoid) and T = longest_period_s(), max(D + 0.75 T, 1.25 T). A speed step shaped
// by the zero-vibration shaper takes D + T/2 on the linear pendulum.
double duration_yardstick_s(const ManeuverRequest& r);

// The tighter yardstick Y2 of the command families beyond bang-coast-bang (docs/optimizer.md):
// max(D + 0.4 T, D / 2 + 0.6 T), D and T as for duration_yardstick_s(): a little above the
// speed-limited optimum, which takes (D + T) / 2 for D <= T and at most D + T / 3.
double second_duration_yardstick_s(const ManeuverRequest& r);

// The bound on every tf: max_duration when given, else the slowest axis at its speed limit plus
// six longest periods (room for the servos' creep) and, on the servo model, the time the servos'
// slow position mode takes to drain the error a move at that speed leaves (under
// Saturation::avoid nothing else may drain it: docs/optimizer.md), at most kMaxTimeHorizon_s
// (and never below the kinematic bound).
double time_horizon_s(const ManeuverRequest& r);
// The time horizon the request would have without max_duration: what searches that must not
// depend on the bound (so that a larger bound never gives a longer plan) stay within.
double own_time_horizon_s(const ManeuverRequest& r);

// Every problem with a request; empty when it can be optimized.
std::vector<RequestIssue> validate(const ManeuverRequest& r);

}  // namespace swingfree
