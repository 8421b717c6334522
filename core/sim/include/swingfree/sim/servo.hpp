// The joint servo of the seed paper (eqs 4-10), as pure functions of its state. Everything is on
// the motor shaft: angles and speeds of the motor, in rad and rad/s.
#pragma once

#include <vector>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"

namespace swingfree {

// Eq 9: amplifier input saturation.
inline double servo_saturate(const ServoParams& p, double v_in_V) {
  return v_in_V >= p.v_max_V ? p.v_max_V : (v_in_V <= p.v_min_V ? p.v_min_V : v_in_V);
}

// Eq 10: motor dead-zone.
inline double servo_deadzone(const ServoParams& p, double v_c_V) {
  if (v_c_V > p.v_deadzone_V) return v_c_V - p.v_deadzone_V;
  if (v_c_V < -p.v_deadzone_V) return v_c_V + p.v_deadzone_V;
  return 0.0;
}

// Motor voltage V_m from eqs 4-7 given the commanded motor speed and the position error
// (commanded minus measured motor angle).
inline double servo_motor_voltage(const ServoParams& p, double cmd_rate_rad_s,
                                  double motor_rate_rad_s, double position_error_rad) {
  const double v_in = (p.kp_V_s_per_rad + p.kf_V_s_per_rad) * cmd_rate_rad_s -
                      p.kp_V_s_per_rad * motor_rate_rad_s + p.ki_V_per_rad * position_error_rad;
  return servo_deadzone(p, servo_saturate(p, v_in) + p.v_bias_V);
}

// Eq 8 solved for the motor acceleration.
inline double servo_motor_acceleration(const ServoParams& p, double motor_voltage_V,
                                       double motor_rate_rad_s) {
  return (p.km_rad_per_V_s * motor_voltage_V - motor_rate_rad_s) / p.tau_s;
}

// The position error (command minus motor angle) the integral path holds when the servo is at
// rest with zero command. Of all rest states, the one with the smallest |error|: with a
// dead-zone wider than the bias this is zero. Returns false where no rest state exists (the bias
// cannot be held within the saturation limits, or ki = 0 with a bias beyond the dead-zone).
bool servo_rest_position_error(const ServoParams& p, double* error_rad);

// The position errors at which the servo rests with zero command: |ki*e + Vb| <= Vdz, a band
// Vdz wide each way (a point without dead-zone). False for ki = 0.
struct ServoRestBand {
  double lo_rad{0.0};
  double hi_rad{0.0};
};
bool servo_rest_band(const ServoParams& p, ServoRestBand* band);

// The position error the servo carries when a joint-rate command (joint rad/s) ends, from rest
// with start_error_rad at t = 0: the servo of eqs 4-10 alone (the payload does not load it; the
// drive chain's effects left out), integrated on its own. A slow integral path (the slew's
// ki*Km/(1 + kp*Km) is 0.088 1/s) carries this error, beyond the rest band, long after the
// command: the error a command's end must drain. Motor rad.
double servo_end_position_error_rad(const ServoParams& p, const RateProfile& joint_rate_cmd,
                                    double start_error_rad);

// The same servo's position error at each of times_s (non-decreasing, from 0), the command zero
// after its end: with the command at rest the joint moves by what the error loses. Motor rad.
std::vector<double> servo_position_errors_rad(const ServoParams& p,
                                              const RateProfile& joint_rate_cmd,
                                              double start_error_rad,
                                              const std::vector<double>& times_s);

// Steady joint speed with the amplifier saturated, Km*(Vmax + Vb - Vdz)/N (positive direction)
// or Km*(Vmin + Vb + Vdz)/N (negative direction); in joint rad/s.
double servo_saturated_joint_speed(const ServoParams& p, bool positive_direction);

// The linear range's slow position mode (docs/physics.md, "Linear range"): its rate, the slow
// root of tau*s^2 + (1 + kp*Km)*s + ki*Km, about ki*Km/(1 + kp*Km) (1/s; the slew's 0.088), and
// the lag (1 - Km*kf)/(Km*ki) (s) by which a steady command rate puts the position error beyond
// its rest band's edge (error = lag * rate). At zero command nothing else drains that error; a
// command against the move drains lag * rate of each unit it travels (the speed loop's
// shortfall) besides. Zero rate for ki = 0.
struct ServoSlowMode {
  double rate_per_s{0.0};
  double lag_s{0.0};
};
ServoSlowMode servo_slow_mode(const ServoParams& p);

}  // namespace swingfree
