// Truth models for withheld-effect validation: the nominal model with one library effect switched
// on, at seeded random parameters in a realistic range, and the parameter values a diagnosis
// should recover (by parameter name, with a tolerance).
#pragma once

#include <map>
#include <optional>
#include <random>
#include <string>

#include "swingfree/diagnose/diagnosis_effects.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree::testing {

struct TrueValue {
  double value{0.0};      // SI
  double tolerance{0.0};  // accepted |fitted - value|, SI
};

struct WithheldEffect {
  EffectId effect{EffectId::speed_saturation};
  std::optional<Axis> axis{};
  CraneModel truth{};
  std::map<std::string, TrueValue> values;  // by EffectParam::name
};

// The nominal model with `effect` on (actuator effects on `axis`), parameters drawn from rng.
WithheldEffect withhold(EffectId effect, Axis axis, const CraneModel& nominal, std::mt19937& rng);

// Whether an effect exists for the nominal model (coulomb friction needs a servo). The servo
// model is not withheld: it switches every axis' servo on, not an effect of one axis (the closed
// loop's ideal-nominal case, closed_loop.hpp, flies the servo crane against ideal actuators).
bool applicable(EffectId effect, const CraneModel& nominal);

// The lowest peak command (joint units per s; 0: any) of runs that can show `effect` on `axis`
// of the nominal model. A servo's amplifier bias shows only while its amplifier saturates: below
// that the position loop takes it out. Its runs drive the axis 10 % past the servo's saturated
// speed with the largest bias withhold draws. A speed limit shows only where the runs reach it:
// its runs drive the axis 10 % past the highest limits withhold draws, both ways.
double revealing_peak_rate(EffectId effect, Axis axis, const CraneModel& nominal);

// 1.1 times the faster of a servo axis' two saturated joint speeds (joint units per s) with
// extra_bias_V more amplifier bias either way: a peak command that saturates the axis both ways.
double saturating_peak_rate(const CraneModel& model, Axis axis, double extra_bias_V = 0.0);

}  // namespace swingfree::testing
