#include "swingfree/diagnose/diagnosis_effects.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "swingfree/sim/units.hpp"

namespace swingfree {

namespace {

// Rate extremes of one axis over all runs (max positive, max |negative|): of the commands, and of
// the measured joints (smoothed as the diagnosis smooths them).
struct RateRange {
  double positive{0.0};
  double negative{0.0};
  double peak() const { return std::max(positive, negative); }
};

RateRange commanded_range(const std::vector<MeasuredRun>& runs, int axis) {
  RateRange r;
  for (const MeasuredRun& run : runs) {
    for (double v : run.commands.axis[axis].knot_rates()) {
      r.positive = std::max(r.positive, v);
      r.negative = std::max(r.negative, -v);
    }
  }
  return r;
}

RateRange observed_range(const std::vector<MeasuredRun>& runs, int axis) {
  RateRange r;
  for (const MeasuredRun& run : runs) {
    for (double v : smooth_joint(run.joint[axis], run.sample_hz).rate) {
      r.positive = std::max(r.positive, v);
      r.negative = std::max(r.negative, -v);
    }
  }
  return r;
}

// The range of a speed limit in one direction: not below what the joint was seen to reach
// (0.9 of it, for the smoothing's and the encoder's error), up to several times that (beyond
// which a limit never acts on such runs), joint units per second.
constexpr double kLimitBelowObserved = 0.9;
constexpr double kLimitAboveObserved = 4.0;

// The amplifier voltage limit of a servo at which the joint's saturated speed is `speed` (joint
// units per s, positive or negative): Km (V + Vb -+ Vdz) / N per joint unit, solved for V.
double saturation_voltage(const ServoParams& p, double joint_per_servo_rad, double speed) {
  const double motor_speed = speed * p.gear_ratio / joint_per_servo_rad;
  const double v_m = motor_speed / p.km_rad_per_V_s;
  return v_m + (speed > 0.0 ? p.v_deadzone_V : -p.v_deadzone_V) - p.v_bias_V;
}

// The range of a coulomb friction's transition width, as shares of the fastest motor speed the
// runs show: a transition wider than a third of the speeds the drive runs at is a viscous loss
// more than a coulomb one, and one narrower than a hundredth of them is crossed within a sample
// or two of these logs (a plain sign, as far as they can tell).
constexpr double kFrictionWidthMinShare = 0.01;
constexpr double kFrictionWidthMaxShare = 0.3;

double shortest_cable_m(const std::vector<MeasuredRun>& runs) {
  double l = HUGE_VAL;
  for (const MeasuredRun& run : runs) {
    for (double v : run.joint[static_cast<int>(Axis::hoist)]) l = std::min(l, v);
  }
  return std::isfinite(l) ? l : 1.0;
}

// Actuator candidates of one commanded axis.
void add_axis_candidates(const CraneModel& nominal, Axis axis, const RateRange& cmd,
                         const RateRange& seen, std::vector<EffectCandidate>& out) {
  const bool servo = nominal.actuators.model == ActuatorModel::servo;
  const ServoParams& p = nominal.actuators.of(axis);
  const bool hoist = axis == Axis::hoist;
  auto add = [&](EffectId e, std::vector<EffectParam> params) {
    out.push_back(EffectCandidate{e, axis, std::move(params)});
  };

  // Speed limits from the data, not from the nominal model (which may have none): between what
  // the joint reached and several times that, per commanded direction.
  std::vector<EffectParam> saturation;
  const double lo_pos = kLimitBelowObserved * seen.positive, hi_pos = kLimitAboveObserved * seen.positive;
  const double lo_neg = kLimitBelowObserved * seen.negative, hi_neg = kLimitAboveObserved * seen.negative;
  // The servo's amplifier limits whose saturated joint speeds span those ranges.
  std::vector<EffectParam> voltages;
  const double per_rad = hoist ? nominal.geometry.drum_radius_m : 1.0;
  if (cmd.positive > 0.0 && seen.positive > 0.0) {
    voltages.push_back({"v_max", ParamUnit::volt, saturation_voltage(p, per_rad, lo_pos),
                        saturation_voltage(p, per_rad, hi_pos), true,
                        saturation_voltage(p, per_rad, seen.positive)});
  }
  if (cmd.negative > 0.0 && seen.negative > 0.0) {
    voltages.push_back({"v_min", ParamUnit::volt, saturation_voltage(p, per_rad, -hi_neg),
                        saturation_voltage(p, per_rad, -lo_neg), true,
                        saturation_voltage(p, per_rad, -seen.negative)});
  }
  if (servo) {
    saturation = voltages;
  } else {
    // Ideal actuators: a limit above the peak command never acts.
    if (cmd.positive > 0.0 && seen.positive > 0.0) {
      saturation.push_back({"rate_max", ParamUnit::joint_rate, lo_pos,
                            std::max(1.05 * cmd.positive, 1.5 * seen.positive), true,
                            seen.positive});
    }
    if (cmd.negative > 0.0 && seen.negative > 0.0) {
      saturation.push_back({"rate_min", ParamUnit::joint_rate,
                            -std::max(1.05 * cmd.negative, 1.5 * seen.negative), -lo_neg, true,
                            -seen.negative});
    }
  }
  if (!saturation.empty()) add(EffectId::speed_saturation, std::move(saturation));
  // Ideal actuators: the model's servos instead, their limits from the data.
  if (!servo && !voltages.empty()) add(EffectId::servo_model, std::move(voltages));

  if (servo) {
    add(EffectId::dead_zone, {{"v_deadzone", ParamUnit::volt, 0.0, std::max(1.5, 4.0 * p.v_deadzone_V)}});
    add(EffectId::amplifier_bias, {{"v_bias", ParamUnit::volt, p.v_bias_V - 1.5, p.v_bias_V + 1.5}});
    // The servo's own motor time constant, and a lag of the command ahead of the servo: the
    // servo's feedback hides most of a slower motor, so a lag seen at the joint may be either.
    add(EffectId::motor_lag, {{"tau", ParamUnit::second, 0.5 * p.tau_s, 1.0},
                              {"lag", ParamUnit::second, 0.0, 1.0}});
  } else {
    add(EffectId::dead_zone, {{"deadband", ParamUnit::joint_rate, 0.0, 0.3 * cmd.peak()}});
    add(EffectId::amplifier_bias,
        {{"rate_bias", ParamUnit::joint_rate, -0.1 * cmd.peak(), 0.1 * cmd.peak()}});
    add(EffectId::motor_lag, {{"lag", ParamUnit::second, 0.0, 1.0}});
  }
  add(EffectId::transport_delay, {{"transport_delay", ParamUnit::second, 0.0, 1.0}});
  if (servo) {
    // The friction and the motor speed over which it changes sign, its width from the data.
    const double peak_motor_rad_s = seen.peak() * p.gear_ratio / per_rad;
    add(EffectId::coulomb_friction,
        {{"coulomb_friction", ParamUnit::volt, 0.0, 2.0},
         {"coulomb_friction_width", ParamUnit::motor_rate,
          kFrictionWidthMinShare * peak_motor_rad_s, kFrictionWidthMaxShare * peak_motor_rad_s}});
  }
  add(EffectId::backlash, {{"backlash", ParamUnit::joint, 0.0, hoist ? 0.02 : deg_to_rad(3.0)}});
  add(EffectId::gear_ratio, {{"scale", ParamUnit::ratio, 0.8, 1.25}});
}

// The model field a parameter names.
double& field(const EffectCandidate& c, const std::string& name, CraneModel& m) {
  Effects& e = m.effects;
  if (c.axis) {
    ServoParams& s = m.actuators.of(*c.axis);
    AxisEffects& a = e.of(*c.axis);
    if (name == "v_max") return s.v_max_V;
    if (name == "v_min") return s.v_min_V;
    if (name == "v_deadzone") return s.v_deadzone_V;
    if (name == "v_bias") return s.v_bias_V;
    if (name == "tau") return s.tau_s;
    if (name == "rate_max") return a.rate_max;
    if (name == "rate_min") return a.rate_min;
    if (name == "deadband") return a.deadband;
    if (name == "rate_bias") return a.rate_bias;
    if (name == "lag") return a.lag_s;
    if (name == "transport_delay") return a.transport_delay_s;
    if (name == "coulomb_friction") return a.coulomb_friction_V;
    if (name == "coulomb_friction_width") return a.coulomb_friction_width_rad_s;
    if (name == "backlash") return a.backlash;
    if (name == "scale") return a.scale;
  }
  if (name == "cable_length_offset") return e.cable_length_offset_m;
  if (name == "swing_damping") return e.swing_damping_per_s;
  if (name == "aero_drag") return e.aero_drag_per_m;
  if (name == "wind_x") return e.wind_x_mps2;
  if (name == "wind_y") return e.wind_y_mps2;
  if (name == "sensor_offset_tangential") return e.sensor_offset_tangential_rad;
  if (name == "sensor_offset_radial") return e.sensor_offset_radial_rad;
  if (name == "sensor_delay") return e.sensor_delay_s;
  throw std::logic_error("diagnosis: no model field for parameter " + name);
}

}  // namespace

const char* effect_name(EffectId e) {
  switch (e) {
    case EffectId::speed_saturation: return "speed_saturation";
    case EffectId::dead_zone: return "dead_zone";
    case EffectId::amplifier_bias: return "amplifier_bias";
    case EffectId::motor_lag: return "motor_lag";
    case EffectId::transport_delay: return "transport_delay";
    case EffectId::coulomb_friction: return "coulomb_friction";
    case EffectId::backlash: return "backlash";
    case EffectId::gear_ratio: return "gear_ratio";
    case EffectId::cable_length: return "cable_length";
    case EffectId::swing_damping: return "swing_damping";
    case EffectId::aero_drag: return "aero_drag";
    case EffectId::wind: return "wind";
    case EffectId::sensor_offset: return "sensor_offset";
    case EffectId::sensor_delay: return "sensor_delay";
    case EffectId::servo_model: return "servo_model";
  }
  return "?";
}

Stage effect_stage(EffectId e) {
  switch (e) {
    case EffectId::cable_length:
    case EffectId::swing_damping:
    case EffectId::aero_drag:
    case EffectId::wind: return Stage::payload;
    case EffectId::sensor_offset:
    case EffectId::sensor_delay: return Stage::sensor;
    default: return Stage::actuator;
  }
}

std::string EffectCandidate::label() const {
  std::string s = effect_name(effect);
  if (axis) s += std::string("(") + axis_name(*axis) + ")";
  return s;
}

std::vector<EffectCandidate> effect_candidates(const CraneModel& nominal,
                                               const std::vector<MeasuredRun>& runs) {
  std::vector<EffectCandidate> out;
  for (int a = 0; a < kAxisCount; ++a) {
    const RateRange cmd = commanded_range(runs, a);
    if (cmd.peak() > 0.0) {
      add_axis_candidates(nominal, static_cast<Axis>(a), cmd, observed_range(runs, a), out);
    }
  }
  const double cable = shortest_cable_m(runs);
  out.push_back({EffectId::cable_length,
                 {},
                 {{"cable_length_offset", ParamUnit::metre, -0.4 * cable, 0.4 * cable}}});
  out.push_back({EffectId::swing_damping, {}, {{"swing_damping", ParamUnit::per_second, 0.0, 1.0}}});
  out.push_back({EffectId::aero_drag, {}, {{"aero_drag", ParamUnit::per_metre, 0.0, 5.0}}});
  out.push_back({EffectId::wind,
                 {},
                 {{"wind_x", ParamUnit::metre_per_s2, -1.5, 1.5},
                  {"wind_y", ParamUnit::metre_per_s2, -1.5, 1.5}}});
  out.push_back({EffectId::sensor_offset,
                 {},
                 {{"sensor_offset_tangential", ParamUnit::angle, deg_to_rad(-5.0), deg_to_rad(5.0)},
                  {"sensor_offset_radial", ParamUnit::angle, deg_to_rad(-5.0), deg_to_rad(5.0)}}});
  out.push_back({EffectId::sensor_delay, {}, {{"sensor_delay", ParamUnit::second, 0.0, 1.0}}});
  return out;
}

void apply_effect(const EffectCandidate& c, std::span<const double> values, CraneModel& model) {
  if (c.effect == EffectId::servo_model) model.actuators.model = ActuatorModel::servo;
  for (std::size_t i = 0; i < c.params.size(); ++i) field(c, c.params[i].name, model) = values[i];
}

std::vector<double> effect_values(const EffectCandidate& c, const CraneModel& model) {
  CraneModel m = model;
  std::vector<double> out;
  for (const EffectParam& p : c.params) out.push_back(field(c, p.name, m));
  return out;
}

}  // namespace swingfree
