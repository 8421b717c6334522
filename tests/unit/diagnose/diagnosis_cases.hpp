// The cases the diagnosis is judged on: a true crane (flown by the independent engine), the
// nominal model it is diagnosed against, and what the verdict should be. Single effects of the
// library on every axis they can act on, pairs, a nominal model lacking a mechanism entirely,
// mechanisms outside the library, and clean data. The confusion matrix runs them all
// (scripts/confusion_matrix.sh); the tests run a few.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "independent_crane/crane.hpp"
#include "swingfree/diagnose/diagnosis.hpp"
#include "synthetic_runs.hpp"
#include "withheld_effects.hpp"

namespace swingfree::testing {

// One effect the verdict should name (axis set for actuator effects).
struct ExpectedEffect {
  EffectId effect{EffectId::speed_saturation};
  std::optional<Axis> axis{};
  std::string label() const;
};

enum class CaseKind { single, pair, missing_mechanism, outside_library, clean };
const char* case_kind_name(CaseKind k);

struct DiagnosisCase {
  std::string name;  // e.g. "motor_lag(luff)", "transport_delay(slew)+swing_damping"
  CaseKind kind{CaseKind::single};
  independent_crane::Crane truth{};
  CraneModel nominal{};
  SyntheticSpec spec{};
  std::vector<ExpectedEffect> expected;  // empty for outside-library and clean cases
  // Outside the library: the stage whose "unexplained" remainder the verdict should name.
  std::optional<Stage> unexplained_stage{};
  std::vector<WithheldEffect> withheld;  // the library effects switched on, with their values
};

// Every case for the nominal model (paper_servo_model or paper_ideal_model), `trials` draws of
// each, seeded.
std::vector<DiagnosisCase> diagnosis_cases(const CraneModel& nominal, int trials,
                                           std::uint32_t seed, int runs_per_case);

// Verdict checks: the right effects (all expected ones selected, the first one first-ranked for a
// single) with their stage where the gap lies; "unexplained" at the right stage; an empty
// verdict on clean data.
bool verdict_right(const DiagnosisCase& c, const DiagnosisReport& r);

}  // namespace swingfree::testing
