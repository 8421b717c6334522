#include "withheld_effects.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swingfree/sim/units.hpp"

namespace swingfree::testing {

namespace {

// The servo amplifier bias withhold adds to the nominal's, either sign (V).
constexpr double kBiasShiftMinV = 0.4;
constexpr double kBiasShiftMaxV = 0.9;

// The servo amplifier limits withhold draws for a speed saturation, either way (V).
constexpr double kLimitMinV = 5.0;
constexpr double kLimitMaxV = 7.5;

// The motor speed over which the independent engine's coulomb friction changes sign
// (tests/independent_crane/src/drive.cpp): the truth a fitted width is held to.
constexpr double kEngineFrictionWidth_rad_s = 0.7;

// Drive-chain rates and lost motion per degree of slew or luff: the hoist pays out about
// 0.004 m/s where the boom turns 1 deg/s in these maneuvers (0.1-0.2 m against 25-45 deg).
double joint_unit(Axis axis) { return axis == Axis::hoist ? 0.004 : deg_to_rad(1.0); }

// The rate limits withhold draws on ideal actuators, either way, in joint_unit per s.
constexpr double kIdealLimitMin = 6.0;
constexpr double kIdealLimitMax = 9.0;

}  // namespace

bool applicable(EffectId effect, const CraneModel& nominal) {
  if (effect == EffectId::servo_model) return false;
  return effect != EffectId::coulomb_friction ||
         nominal.actuators.model == ActuatorModel::servo;
}

double saturating_peak_rate(const CraneModel& model, Axis axis, double extra_bias_V) {
  // Saturated joint speed Km (V + Vb -+ Vdz) / N per direction (docs/physics.md), joint units.
  const ServoParams& p = model.actuators.of(axis);
  const double per_volt =
      p.km_rad_per_V_s / p.gear_ratio * (axis == Axis::hoist ? model.geometry.drum_radius_m : 1.0);
  const double up = per_volt * (p.v_max_V + p.v_bias_V - p.v_deadzone_V);
  const double down = -per_volt * (p.v_min_V + p.v_bias_V + p.v_deadzone_V);
  return 1.1 * (std::max(up, down) + per_volt * extra_bias_V);
}

double revealing_peak_rate(EffectId effect, Axis axis, const CraneModel& nominal) {
  const bool servo = nominal.actuators.model == ActuatorModel::servo;
  if (effect == EffectId::amplifier_bias && servo) {
    return saturating_peak_rate(nominal, axis, kBiasShiftMaxV);
  }
  if (effect == EffectId::speed_saturation) {
    if (!servo) return 1.1 * kIdealLimitMax * joint_unit(axis);
    // Past the saturated speeds of the highest limits withhold draws, both ways.
    CraneModel highest = nominal;
    highest.actuators.of(axis).v_max_V = kLimitMaxV;
    highest.actuators.of(axis).v_min_V = -kLimitMaxV;
    return saturating_peak_rate(highest, axis);
  }
  return 0.0;
}

// Longer than most: one switch case per library effect, a table of ranges best read in one piece.
WithheldEffect withhold(EffectId effect, Axis axis, const CraneModel& nominal, std::mt19937& rng) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto sign = [&] { return uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0; };
  WithheldEffect w;
  w.effect = effect;
  if (effect_stage(effect) == Stage::actuator) w.axis = axis;
  w.truth = nominal;
  ServoParams& servo = w.truth.actuators.of(axis);
  AxisEffects& chain = w.truth.effects.of(axis);
  Effects& fx = w.truth.effects;
  const bool is_servo = nominal.actuators.model == ActuatorModel::servo;
  const double unit = joint_unit(axis);
  const double play = axis == Axis::hoist ? 0.0025 : deg_to_rad(1.0);
  auto set = [&](const std::string& name, double& field, double value, double tolerance) {
    field = value;
    w.values[name] = {value, tolerance};
  };
  switch (effect) {
    case EffectId::speed_saturation:
      if (is_servo) {
        set("v_max", servo.v_max_V, uniform(kLimitMinV, kLimitMaxV), 0.3);
        set("v_min", servo.v_min_V, -uniform(kLimitMinV, kLimitMaxV), 0.3);
      } else {
        set("rate_max", chain.rate_max, unit * uniform(kIdealLimitMin, kIdealLimitMax),
            unit * 0.3);
        set("rate_min", chain.rate_min, -unit * uniform(kIdealLimitMin, kIdealLimitMax),
            unit * 0.3);
      }
      break;
    case EffectId::dead_zone:
      if (is_servo) {
        set("v_deadzone", servo.v_deadzone_V, uniform(0.8, 1.4), 0.15);
      } else {
        set("deadband", chain.deadband, unit * uniform(0.5, 1.5), unit * 0.15);
      }
      break;
    case EffectId::amplifier_bias:
      if (is_servo) {
        set("v_bias", servo.v_bias_V, servo.v_bias_V + sign() * uniform(kBiasShiftMinV, kBiasShiftMaxV), 0.1);
      } else {
        set("rate_bias", chain.rate_bias, sign() * unit * uniform(0.3, 0.8), unit * 0.05);
      }
      break;
    case EffectId::motor_lag:
      if (is_servo) {
        set("tau", servo.tau_s, uniform(0.1, 0.3), 0.03);
        set("lag", chain.lag_s, 0.0, 0.03);  // the candidate's command lag stays off
      } else {
        set("lag", chain.lag_s, uniform(0.1, 0.3), 0.03);
      }
      break;
    case EffectId::transport_delay:
      set("transport_delay", chain.transport_delay_s, uniform(0.1, 0.3), 0.02);
      break;
    case EffectId::coulomb_friction:
      set("coulomb_friction", chain.coulomb_friction_V, uniform(0.5, 1.2), 0.15);
      set("coulomb_friction_width", chain.coulomb_friction_width_rad_s, kEngineFrictionWidth_rad_s,
          0.2);
      break;
    case EffectId::backlash:
      set("backlash", chain.backlash, play * uniform(0.8, 2.0), play * 0.2);
      break;
    case EffectId::gear_ratio:
      set("scale", chain.scale, 1.0 + sign() * uniform(0.04, 0.1), 0.01);
      break;
    case EffectId::cable_length:
      set("cable_length_offset", fx.cable_length_offset_m, sign() * uniform(0.08, 0.2), 0.02);
      break;
    case EffectId::swing_damping:
      set("swing_damping", fx.swing_damping_per_s, uniform(0.1, 0.4), 0.04);
      break;
    case EffectId::aero_drag:
      set("aero_drag", fx.aero_drag_per_m, uniform(1.0, 4.0), 0.5);
      break;
    case EffectId::wind: {
      const double magnitude = uniform(0.2, 0.6), direction = uniform(0.0, 2.0 * kPi);
      set("wind_x", fx.wind_x_mps2, magnitude * std::cos(direction), 0.03);
      set("wind_y", fx.wind_y_mps2, magnitude * std::sin(direction), 0.03);
      break;
    }
    case EffectId::sensor_offset:
      set("sensor_offset_tangential", fx.sensor_offset_tangential_rad,
          sign() * deg_to_rad(uniform(0.5, 2.0)), deg_to_rad(0.05));
      set("sensor_offset_radial", fx.sensor_offset_radial_rad,
          sign() * deg_to_rad(uniform(0.5, 2.0)), deg_to_rad(0.05));
      break;
    case EffectId::sensor_delay:
      set("sensor_delay", fx.sensor_delay_s, uniform(0.1, 0.3), 0.02);
      break;
    case EffectId::servo_model:
      throw std::invalid_argument("withhold: the servo model is not an effect of one axis");
  }
  return w;
}

}  // namespace swingfree::testing
