#include "swingfree/sim/servo.hpp"

#include <cmath>

namespace swingfree {

bool servo_rest_position_error(const ServoParams& p, double* error_rad) {
  // At rest the motor voltage is zero: |ki*e + Vb| <= Vdz with ki*e inside the saturation band.
  double held_V = 0.0;  // the integral path's output ki*e
  if (p.v_bias_V > p.v_deadzone_V) {
    held_V = p.v_deadzone_V - p.v_bias_V;
  } else if (p.v_bias_V < -p.v_deadzone_V) {
    held_V = -p.v_deadzone_V - p.v_bias_V;
  }
  if (held_V == 0.0) {
    *error_rad = 0.0;
    return true;
  }
  if (p.ki_V_per_rad == 0.0 || held_V > p.v_max_V || held_V < p.v_min_V) return false;
  *error_rad = held_V / p.ki_V_per_rad;
  return true;
}

double servo_saturated_joint_speed(const ServoParams& p, bool positive_direction) {
  const double v = positive_direction ? servo_deadzone(p, p.v_max_V + p.v_bias_V)
                                      : servo_deadzone(p, p.v_min_V + p.v_bias_V);
  return p.km_rad_per_V_s * v / p.gear_ratio;
}

}  // namespace swingfree
