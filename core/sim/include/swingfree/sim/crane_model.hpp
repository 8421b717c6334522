// The crane model: geometry, joint actuators and optional effects. A plain value type; every
// field is SI (m, s, rad, V) unless its name says otherwise. The defaults are the seed paper's
// 1/16-scale boom crane (Tables 1 and 2) with the gear-ratio reading of docs/physics.md.
#pragma once

#include <array>
#include <string>

namespace swingfree {

// Joint axes. The hoist "joint" seen by users is the cable length; its servo drives the drum.
enum class Axis { slew = 0, luff = 1, hoist = 2 };
inline constexpr int kAxisCount = 3;
const char* axis_name(Axis axis);

struct CraneGeometry {
  double boom_length_m{2.37};
  double pivot_offset_m{0.0};  // radial distance of the boom pivot from the slew axis
  double drum_radius_m{0.017};  // hoist drum: dL/dt = drum_radius * drum rate
  double cable_length_m{1.0};   // nominal cable length (used where a start gives none)
  double gravity_mps2{9.81};
};

// One joint servo (seed eqs 4-10), acting on the motor shaft: motor angle = gear_ratio * joint
// angle. Gains are per motor-shaft radian; voltages in volts.
struct ServoParams {
  double kf_V_s_per_rad{0.0};   // speed feed-forward gain
  double kp_V_s_per_rad{0.0};   // speed-error gain
  double ki_V_per_rad{0.0};     // position-error gain
  double v_min_V{-10.0};        // amplifier input saturation
  double v_max_V{10.0};
  double v_deadzone_V{0.0};     // motor dead-zone half-width
  double v_bias_V{0.0};         // amplifier bias (and slight gravity load)
  double km_rad_per_V_s{0.0};   // motor speed per volt
  double tau_s{0.01};           // motor time constant (1/alpha_m)
  double gear_ratio{1.0};       // motor angle / joint angle
};

enum class ActuatorModel { servo, ideal };

struct Actuators {
  ActuatorModel model{ActuatorModel::servo};
  std::array<ServoParams, kAxisCount> servo{};  // indexed by Axis
  const ServoParams& of(Axis axis) const { return servo[static_cast<int>(axis)]; }
  ServoParams& of(Axis axis) { return servo[static_cast<int>(axis)]; }
};

// Effects on one axis' drive chain, for either actuator model. The chain, in order:
//   command -> transport delay -> dead-band -> bias -> rate limit -> lag   (the conditioned command)
//   -> actuator (servo or ideal) -> scale (gear-ratio error) -> backlash   (the joint)
// Rates in joint units per second (rad/s for slew and luff, m/s of cable for hoist). Every
// default leaves the chain exact.
struct AxisEffects {
  double transport_delay_s{0.0};  // the actuator acts on the command this much later
  double deadband{0.0};           // |rate| below this is lost; beyond it the rate is reduced by it
  double rate_bias{0.0};          // added to the commanded rate
  double rate_max{kNoRateLimit};  // the conditioned command is clamped to [rate_min, rate_max]
  double rate_min{-kNoRateLimit};
  double lag_s{0.0};              // first-order lag of the conditioned command
  double coulomb_friction_V{0.0};  // servo only: motor voltage lost to friction, against motion
  // Servo only: the motor speed over which the friction changes sign, F tanh(motor rate / width)
  // (rad/s of the motor); a real drive's transition is as unknown as its friction.
  double coulomb_friction_width_rad_s{2.0};
  double backlash{0.0};           // lost motion on reversal (rad or m)
  double scale{1.0};              // joint motion per modeled actuator motion

  static constexpr double kNoRateLimit = 1e300;
};

// Effects that every model can switch on. Zero means "absent".
struct Effects {
  double initial_swing_tangential_rad{0.0};  // initial deflection from the rest direction
  double initial_swing_radial_rad{0.0};
  double wind_x_mps2{0.0};  // steady horizontal acceleration on the payload, world frame
  double wind_y_mps2{0.0};
  double swing_damping_per_s{0.0};  // linear damping of payload velocity relative to the boom tip
  double aero_drag_per_m{0.0};      // quadratic drag: acceleration -k |v| v, v the payload velocity
  double cable_length_offset_m{0.0};  // true cable length minus the measured hoist length
  double sensor_offset_tangential_rad{0.0};  // added to the reported swing angles
  double sensor_offset_radial_rad{0.0};
  double sensor_delay_s{0.0};  // the swing sensor reports the swing this much late
  std::array<AxisEffects, kAxisCount> axis{};  // indexed by Axis
  const AxisEffects& of(Axis a) const { return axis[static_cast<int>(a)]; }
  AxisEffects& of(Axis a) { return axis[static_cast<int>(a)]; }
};

struct CraneModel {
  CraneGeometry geometry{};
  Actuators actuators{};
  Effects effects{};
};

// The seed paper's crane with its servo model (Table 2, gear ratios 100/100/10).
CraneModel paper_servo_model();
// The same crane with ideal actuators: joint = integral of the command.
CraneModel paper_ideal_model();

}  // namespace swingfree
