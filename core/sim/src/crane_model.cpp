#include "swingfree/sim/crane_model.hpp"

#include "swingfree/sim/units.hpp"

namespace swingfree {

const char* axis_name(Axis axis) {
  switch (axis) {
    case Axis::slew: return "slew";
    case Axis::luff: return "luff";
    case Axis::hoist: return "hoist";
  }
  return "?";
}

namespace {

// Table 2 lists gains per motor degree (V per deg/s, V per deg, deg/s per V).
ServoParams table2_servo(double kf, double kp, double ki, double v_min, double v_max,
                         double v_deadzone, double v_bias, double km, double gear_ratio) {
  ServoParams p;
  p.kf_V_s_per_rad = kf / deg_to_rad(1.0);
  p.kp_V_s_per_rad = kp / deg_to_rad(1.0);
  p.ki_V_per_rad = ki / deg_to_rad(1.0);
  p.v_min_V = v_min;
  p.v_max_V = v_max;
  p.v_deadzone_V = v_deadzone;
  p.v_bias_V = v_bias;
  p.km_rad_per_V_s = deg_to_rad(km);
  p.tau_s = 0.01;
  p.gear_ratio = gear_ratio;
  return p;
}

}  // namespace

CraneModel paper_servo_model() {
  CraneModel m;
  m.actuators.model = ActuatorModel::servo;
  m.actuators.of(Axis::slew) = table2_servo(0.0053, 0.05, 0.005, -10, 10, 0.35, -0.33, 145, 100);
  m.actuators.of(Axis::luff) = table2_servo(0.0056, 0.02, 0.025, -11.3, 11.3, 0, -1.85, 143, 100);
  m.actuators.of(Axis::hoist) = table2_servo(0.0050, 0.02, 0.025, -10, 11, 0, 0.50, 177, 10);
  return m;
}

CraneModel paper_ideal_model() {
  CraneModel m = paper_servo_model();
  m.actuators.model = ActuatorModel::ideal;
  return m;
}

}  // namespace swingfree
