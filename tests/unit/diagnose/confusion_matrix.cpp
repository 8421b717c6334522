// diagnosis_confusion: withheld-effect sweep over the whole effect library. For every effect and
// trial, runs are generated on the nominal model with that effect on (seeded random parameters,
// synthetic_runs noise), diagnosed against the nominal model, and the top-ranked effect is counted.
// Prints one line per trial and a Markdown confusion matrix (rows: true effect, columns: the
// verdict's first effect or "none"). scripts/confusion_matrix.sh runs it.
//
// Usage: diagnosis_confusion [--nominal servo|ideal] [--trials N] [--runs N] [--seed S]
//                            [--effect ID]... [--none]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/units.hpp"
#include "synthetic_runs.hpp"
#include "withheld_effects.hpp"

using namespace swingfree;

namespace {

struct Args {
  bool servo{true};
  int trials{2};
  int runs{4};
  unsigned seed{1};
  std::vector<EffectId> effects;
  bool include_none{true};
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "%s needs a value\n", s.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (s == "--nominal") a.servo = next() != "ideal";
    else if (s == "--trials") a.trials = std::atoi(next().c_str());
    else if (s == "--runs") a.runs = std::atoi(next().c_str());
    else if (s == "--seed") a.seed = static_cast<unsigned>(std::atoi(next().c_str()));
    else if (s == "--effect") {
      const std::string id = next();
      for (int e = 0; e < kEffectCount; ++e) {
        if (id == effect_name(static_cast<EffectId>(e))) a.effects.push_back(static_cast<EffectId>(e));
      }
    } else {
      std::fprintf(stderr, "unknown argument %s\n", s.c_str());
      std::exit(2);
    }
  }
  if (a.effects.empty()) {
    for (int e = 0; e < kEffectCount; ++e) a.effects.push_back(static_cast<EffectId>(e));
  } else {
    a.include_none = false;
  }
  return a;
}

std::string verdict_of(const DiagnosisReport& r) {
  return r.selected.empty() ? "none" : effect_name(r.selected.front().candidate.effect);
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  const CraneModel nominal = args.servo ? paper_servo_model() : paper_ideal_model();
  std::map<std::string, std::map<std::string, int>> matrix;
  std::vector<std::string> rows;
  std::mt19937 rng(args.seed);
  auto trial = [&](const std::string& truth_name, const CraneModel& truth, unsigned seed) {
    testing::SyntheticSpec spec;
    spec.runs = args.runs;
    spec.seed = seed;
    const auto runs = testing::synthetic_runs(truth, spec);
    const auto t0 = std::chrono::steady_clock::now();
    const DiagnosisReport r = diagnose(nominal, runs);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string got = verdict_of(r);
    ++matrix[truth_name][got];
    std::printf("%-18s -> %-18s where %s/%s/%s  held-out %.3f -> %.3f deg (%.0f %%)  %.1f s  [",
                truth_name.c_str(), got.c_str(), stage_name(r.nominal.where().stage),
                channel_name(r.nominal.where().channel), phase_name(r.nominal.where().phase),
                rad_to_deg(r.heldout_rms_before_rad), rad_to_deg(r.heldout_rms_after_rad),
                r.heldout_shrink_pct, seconds);
    for (const auto& s : r.selected) {
      std::printf(" %s", s.candidate.label().c_str());
      for (std::size_t i = 0; i < s.values.size(); ++i) {
        std::printf(" %s=%.4g", s.candidate.params[i].name.c_str(), s.values[i]);
      }
    }
    std::printf(" ]\n");
    std::fflush(stdout);
  };
  for (EffectId e : args.effects) {
    if (!testing::applicable(e, nominal)) continue;
    rows.push_back(effect_name(e));
    for (int t = 0; t < args.trials; ++t) {
      const testing::WithheldEffect w = testing::withhold(e, Axis::slew, nominal, rng);
      std::printf("truth:");
      for (const auto& [name, v] : w.values) std::printf(" %s=%.4g", name.c_str(), v.value);
      std::printf("\n");
      trial(effect_name(e), w.truth, args.seed * 1000u + static_cast<unsigned>(t) * 17u + static_cast<unsigned>(e));
    }
  }
  if (args.include_none) {
    rows.push_back("none");
    for (int t = 0; t < args.trials; ++t) trial("none", nominal, args.seed * 1000u + 999u + t);
  }

  std::vector<std::string> cols = rows;
  if (!args.include_none) cols.push_back("none");
  std::printf("\n| true \\ diagnosed |");
  for (const auto& c : cols) std::printf(" %s |", c.c_str());
  std::printf("\n|---|");
  for (std::size_t i = 0; i < cols.size(); ++i) std::printf("---|");
  std::printf("\n");
  for (const auto& r : rows) {
    std::printf("| %s |", r.c_str());
    int other = 0;
    for (const auto& [k, v] : matrix[r]) {
      if (std::find(cols.begin(), cols.end(), k) == cols.end()) other += v;
    }
    for (const auto& c : cols) {
      const int v = matrix[r].count(c) ? matrix[r][c] : 0;
      std::printf(" %s |", v ? std::to_string(v).c_str() : ".");
    }
    if (other) std::printf(" (+%d other)", other);
    std::printf("\n");
  }
  return 0;
}
