#include "swingfree/sim/servo.hpp"

#include <algorithm>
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

bool servo_rest_band(const ServoParams& p, ServoRestBand* band) {
  if (p.ki_V_per_rad <= 0.0) return false;
  band->lo_rad = (-p.v_deadzone_V - p.v_bias_V) / p.ki_V_per_rad;
  band->hi_rad = (p.v_deadzone_V - p.v_bias_V) / p.ki_V_per_rad;
  return true;
}

double servo_end_position_error_rad(const ServoParams& p, const RateProfile& joint_rate_cmd,
                                    double start_error_rad) {
  return servo_position_errors_rad(p, joint_rate_cmd, start_error_rad,
                                   {joint_rate_cmd.end_time_s()})
      .front();
}

std::vector<double> servo_position_errors_rad(const ServoParams& p,
                                              const RateProfile& joint_rate_cmd,
                                              double start_error_rad,
                                              const std::vector<double>& times_s) {
  // Classic RK4 on (error, motor speed) in steps of at most 0.5 ms: the loop's fastest pole,
  // (1 + kp Km) / tau, is 825 1/s on the slew.
  constexpr double kMaxStep_s = 5e-4;
  const auto derivative = [&](double t, double e, double w, double* de, double* dw) {
    const double cmd = p.gear_ratio * joint_rate_cmd.rate_at(t);
    *de = cmd - w;
    *dw = servo_motor_acceleration(p, servo_motor_voltage(p, cmd, w, e), w);
  };
  std::vector<double> out;
  out.reserve(times_s.size());
  double e = start_error_rad, w = 0.0, t0 = 0.0;
  for (double t_end : times_s) {
    const int steps = std::max(1, static_cast<int>(std::ceil((t_end - t0) / kMaxStep_s)));
    const double h = (t_end - t0) / steps;
    for (int k = 0; k < steps; ++k) {
      const double t = t0 + k * h;
      double e1, w1, e2, w2, e3, w3, e4, w4;
      derivative(t, e, w, &e1, &w1);
      derivative(t + 0.5 * h, e + 0.5 * h * e1, w + 0.5 * h * w1, &e2, &w2);
      derivative(t + 0.5 * h, e + 0.5 * h * e2, w + 0.5 * h * w2, &e3, &w3);
      derivative(t + h, e + h * e3, w + h * w3, &e4, &w4);
      e += h / 6.0 * (e1 + 2.0 * e2 + 2.0 * e3 + e4);
      w += h / 6.0 * (w1 + 2.0 * w2 + 2.0 * w3 + w4);
    }
    out.push_back(e);
    t0 = t_end;
  }
  return out;
}

double servo_saturated_joint_speed(const ServoParams& p, bool positive_direction) {
  const double v = positive_direction ? servo_deadzone(p, p.v_max_V + p.v_bias_V)
                                      : servo_deadzone(p, p.v_min_V + p.v_bias_V);
  return p.km_rad_per_V_s * v / p.gear_ratio;
}

ServoSlowMode servo_slow_mode(const ServoParams& p) {
  const double km = p.km_rad_per_V_s;
  if (p.ki_V_per_rad == 0.0) return {};
  // The slow root of tau s^2 + b s + c, written so that it does not cancel for small tau.
  const double b = 1.0 + p.kp_V_s_per_rad * km;
  const double c = p.ki_V_per_rad * km;
  const double discriminant = std::max(0.0, b * b - 4.0 * p.tau_s * c);
  return {2.0 * c / (b + std::sqrt(discriminant)), (1.0 - km * p.kf_V_s_per_rad) / c};
}

}  // namespace swingfree
