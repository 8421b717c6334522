// The effect library of the diagnosis: each candidate is an effect (and the axis it acts on) with
// bounded parameters that map onto model fields (docs/diagnosis.md has the table). On an ideal
// nominal model the actuator candidates switch on the drive-chain effects of AxisEffects; on a
// servo nominal model saturation, dead-zone, bias and lag re-fit the servo's own parameters. An
// ideal nominal model may also switch its servos on (`servo_model`): a joint that winds up and
// creeps onto its target is a servo, which no drive-chain effect of ideal actuators reproduces.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/diagnose/diagnosis_stages.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree {

// The effects of the library, by their report ids.
enum class EffectId {
  speed_saturation,
  dead_zone,
  amplifier_bias,
  motor_lag,
  transport_delay,
  coulomb_friction,
  backlash,
  gear_ratio,
  cable_length,
  swing_damping,
  aero_drag,
  wind,
  sensor_offset,
  sensor_delay,
  // Ideal nominal only: the model's own servos (ActuatorModel::servo, every axis) with the
  // candidate axis' saturation voltages fitted to the data.
  servo_model,
};
inline constexpr int kEffectCount = 15;

// The effect's id as it appears in reports ("speed_saturation", ...).
const char* effect_name(EffectId e);
// The stage an effect acts in.
Stage effect_stage(EffectId e);

// What a parameter's SI value measures, so that the edge can convert it to user units.
enum class ParamUnit {
  joint,       // rad (slew, luff) or m (hoist)
  joint_rate,  // rad/s (slew, luff) or m/s (hoist)
  motor_rate,  // rad/s of the axis' motor
  angle,       // rad
  volt,
  second,
  per_second,
  per_metre,
  metre,
  metre_per_s2,
  ratio,
};

// One fitted parameter of a candidate.
struct EffectParam {
  std::string name;  // the model field's name without unit, e.g. "v_max", "rate_max", "wind_x"
  ParamUnit unit{ParamUnit::ratio};
  double lo{0.0};  // bounds of the fit, SI
  double hi{0.0};
  // A limit: beyond the value the runs reach the loss is flat, and the minimum sits at a kink
  // next to the flat, so the fit scans it finely before polishing.
  bool limit{false};
  // A limit's value that holds the joint to the fastest speed the runs show (SI): where the kink
  // lies if they saturate. It sits a few per cent of the range from its near end, between the
  // coarse scan's points, so the scan tries it too.
  std::optional<double> reached{};
};

// One candidate of the diagnosis: an effect, the axis it acts on and its bounded parameters.
struct EffectCandidate {
  EffectId effect{EffectId::speed_saturation};
  std::optional<Axis> axis{};  // set for actuator effects
  std::vector<EffectParam> params;
  Stage stage() const { return effect_stage(effect); }
  // "speed_saturation" or "speed_saturation(slew)".
  std::string label() const;
};

// Every candidate that the runs can reveal on top of the nominal model: actuator effects on the
// axes the runs command (saturation only in the directions they command), coulomb friction only
// for a servo nominal model, the servo model only for an ideal one, every payload and sensor
// effect. Bounds are physical ranges scaled
// by the runs' commanded rates and cable lengths.
std::vector<EffectCandidate> effect_candidates(const CraneModel& nominal,
                                               const std::vector<MeasuredRun>& runs);

// Writes the parameter values (SI, one per param) into the model's fields; `servo_model` also
// switches the model's actuators to its servos.
void apply_effect(const EffectCandidate& c, std::span<const double> values, CraneModel& model);

// The values the model's fields hold now, one per param (e.g. the nominal model's v_max).
std::vector<double> effect_values(const EffectCandidate& c, const CraneModel& model);

}  // namespace swingfree
