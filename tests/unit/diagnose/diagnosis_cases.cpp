#include "diagnosis_cases.hpp"

#include <algorithm>
#include <random>

namespace swingfree::testing {

namespace {

constexpr Axis kAxes[] = {Axis::slew, Axis::luff, Axis::hoist};

// The runs that show an axis: the hoist only moves in its own cases (they take longer).
SyntheticSpec spec_for(std::uint32_t seed, int runs, bool hoist) {
  SyntheticSpec s;
  s.runs = runs;
  s.seed = seed;
  s.move_hoist = hoist;
  return s;
}

// A case of library effects switched on one after the other on the nominal model.
DiagnosisCase library_case(CaseKind kind, const CraneModel& nominal,
                           const std::vector<ExpectedEffect>& effects, std::mt19937& rng,
                           std::uint32_t seed, int runs) {
  DiagnosisCase c;
  c.kind = kind;
  c.nominal = nominal;
  CraneModel truth = nominal;
  bool hoist = false;
  for (const ExpectedEffect& e : effects) {
    const WithheldEffect w = withhold(e.effect, e.axis.value_or(Axis::slew), truth, rng);
    truth = w.truth;
    c.withheld.push_back(w);
    c.expected.push_back(e);
    c.name += (c.name.empty() ? "" : "+") + e.label();
    hoist = hoist || e.axis == Axis::hoist;
  }
  c.truth.model = truth;
  c.spec = spec_for(seed, runs, hoist);
  for (const ExpectedEffect& e : effects) {
    if (!e.axis) continue;
    double& peak = c.spec.min_peak_rate[static_cast<int>(*e.axis)];
    peak = std::max(peak, revealing_peak_rate(e.effect, *e.axis, nominal));
  }
  return c;
}

// Pairs: two effects of one axis, of two axes, of an actuator and the payload or the sensor, of
// the payload and the sensor.
std::vector<std::vector<ExpectedEffect>> pairs() {
  using E = EffectId;
  return {{{E::speed_saturation, Axis::slew}, {E::transport_delay, Axis::slew}},
          {{E::motor_lag, Axis::luff}, {E::swing_damping, {}}},
          {{E::transport_delay, Axis::slew}, {E::sensor_offset, {}}},
          {{E::cable_length, {}}, {E::sensor_delay, {}}},
          {{E::dead_zone, Axis::slew}, {E::wind, {}}},
          {{E::backlash, Axis::luff}, {E::gear_ratio, Axis::slew}}};
}

// Mechanisms the library lacks, both in the payload stage: an elastic boom tip and a hook with
// a second pendulum, at seeded random parameters.
DiagnosisCase outside_case(bool boom_tip, const CraneModel& nominal, std::mt19937& rng,
                           std::uint32_t seed, int runs) {
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  DiagnosisCase c;
  c.kind = CaseKind::outside_library;
  c.nominal = nominal;
  c.truth.model = nominal;
  if (boom_tip) {
    c.name = "elastic_boom_tip";
    c.truth.boom_tip = {uniform(1.5, 3.0), uniform(0.02, 0.05), uniform(0.3, 0.8)};
  } else {
    c.name = "hook_pendulum";
    c.truth.hook = {uniform(0.25, 0.5), uniform(1.5, 3.0)};
  }
  c.unexplained_stage = Stage::payload;
  c.spec = spec_for(seed, runs, false);
  return c;
}

bool same(const ExpectedEffect& e, const CandidateScore& s) {
  return s.candidate.effect == e.effect && s.candidate.axis == e.axis;
}

}  // namespace

std::string ExpectedEffect::label() const {
  std::string s = effect_name(effect);
  if (axis) s += std::string("(") + axis_name(*axis) + ")";
  return s;
}

const char* case_kind_name(CaseKind k) {
  switch (k) {
    case CaseKind::single: return "single";
    case CaseKind::pair: return "pair";
    case CaseKind::missing_mechanism: return "missing mechanism";
    case CaseKind::outside_library: return "outside library";
    case CaseKind::clean: return "clean";
  }
  return "?";
}

std::vector<DiagnosisCase> diagnosis_cases(const CraneModel& nominal, int trials,
                                           std::uint32_t seed, int runs_per_case) {
  std::mt19937 rng(seed);
  std::vector<DiagnosisCase> out;
  std::uint32_t run_seed = seed * 1000u;
  for (int t = 0; t < trials; ++t) {
    for (int e = 0; e < kEffectCount; ++e) {
      const EffectId id = static_cast<EffectId>(e);
      if (!applicable(id, nominal)) continue;
      if (effect_stage(id) != Stage::actuator) {
        out.push_back(library_case(CaseKind::single, nominal, {{id, {}}}, rng, ++run_seed, runs_per_case));
        continue;
      }
      for (Axis a : kAxes) {
        out.push_back(library_case(CaseKind::single, nominal, {{id, a}}, rng, ++run_seed, runs_per_case));
      }
    }
    for (const auto& p : pairs()) {
      if (!applicable(p[0].effect, nominal) || !applicable(p[1].effect, nominal)) continue;
      out.push_back(library_case(CaseKind::pair, nominal, p, rng, ++run_seed, runs_per_case));
    }
    if (nominal.actuators.model == ActuatorModel::servo) {
      // A nominal servo model without speed limits, against the paper's crane.
      DiagnosisCase c;
      c.kind = CaseKind::missing_mechanism;
      c.name = "servo_without_limits";
      c.truth.model = nominal;
      c.nominal = nominal;
      c.nominal.actuators.of(Axis::slew).v_max_V = 1000.0;
      c.nominal.actuators.of(Axis::slew).v_min_V = -1000.0;
      c.expected = {{EffectId::speed_saturation, Axis::slew}};
      c.spec = spec_for(++run_seed, runs_per_case, false);
      // Every run saturates the slew both ways: leaving any one out, the others still show both
      // limits, which the nominal model has no trace of.
      c.spec.min_peak_rate[static_cast<int>(Axis::slew)] = saturating_peak_rate(c.truth.model, Axis::slew);
      out.push_back(c);
    }
    out.push_back(outside_case(true, nominal, rng, ++run_seed, runs_per_case));
    out.push_back(outside_case(false, nominal, rng, ++run_seed, runs_per_case));
    DiagnosisCase clean;
    clean.kind = CaseKind::clean;
    clean.name = "none";
    clean.truth.model = nominal;
    clean.nominal = nominal;
    clean.spec = spec_for(++run_seed, runs_per_case, false);
    out.push_back(clean);
  }
  return out;
}

bool verdict_right(const DiagnosisCase& c, const DiagnosisReport& r) {
  switch (c.kind) {
    case CaseKind::clean:
      return r.selected.empty() && !r.unexplained;
    case CaseKind::outside_library:
      return r.unexplained && r.unexplained_where.stage == *c.unexplained_stage;
    default:
      break;
  }
  if (r.selected.empty() || r.unexplained) return false;
  for (const ExpectedEffect& e : c.expected) {
    if (std::none_of(r.selected.begin(), r.selected.end(),
                     [&](const CandidateScore& s) { return same(e, s); })) {
      return false;
    }
  }
  // Where the gap lies: the stage (and for an actuator the axis) of one of the effects.
  const GapCell& where = r.nominal.where();
  return std::any_of(c.expected.begin(), c.expected.end(), [&](const ExpectedEffect& e) {
    return where.stage == effect_stage(e.effect) &&
           (!e.axis || where.channel == axis_channel(*e.axis));
  });
}

}  // namespace swingfree::testing
