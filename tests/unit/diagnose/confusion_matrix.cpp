// diagnosis_confusion: the diagnosis judged on the independent engine's runs over every case of
// diagnosis_cases.hpp (single library effects on every axis, pairs, a nominal lacking a mechanism,
// mechanisms outside the library, clean data). Prints one line per case, the single effects as an
// effect x axis table of right verdicts, and the totals: right effect and stage over the in-library
// cases, outside-library cases answered "unexplained" at the right stage, clean data left empty,
// median held-out shrink. scripts/confusion_matrix.sh runs it.
//
// Usage: diagnosis_confusion [--nominal servo|ideal] [--trials N] [--runs N] [--seed S]
//                            [--only SUBSTRING]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "diagnosis_cases.hpp"
#include "independent_crane/crane.hpp"
#include "swingfree/sim/units.hpp"

using namespace swingfree;
using testing::CaseKind;
using testing::DiagnosisCase;

namespace {

struct Args {
  bool servo{true};
  int trials{1};
  int runs{4};
  unsigned seed{1};
  std::string only;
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
    else if (s == "--only") a.only = next();
    else {
      std::fprintf(stderr, "unknown argument %s\n", s.c_str());
      std::exit(2);
    }
  }
  return a;
}

std::string verdict_of(const DiagnosisReport& r) {
  std::string v;
  for (const CandidateScore& s : r.selected) v += (v.empty() ? "" : "+") + s.candidate.label();
  if (r.unexplained) {
    v += std::string(v.empty() ? "" : " ") + "unexplained@" + stage_name(r.unexplained_where.stage);
  }
  return v.empty() ? "none" : v;
}

void print_case(const DiagnosisCase& c, const DiagnosisReport& r, bool right, double seconds) {
  std::printf("%-5s %-44s -> %-44s where %s/%s/%s  held-out %.3f -> %.3f deg (%.0f %%)  %.1f s  [",
              right ? "ok" : "MISS", c.name.c_str(), verdict_of(r).c_str(),
              stage_name(r.nominal.where().stage), channel_name(r.nominal.where().channel),
              phase_name(r.nominal.where().phase), rad_to_deg(r.heldout_rms_before_rad),
              rad_to_deg(r.heldout_rms_after_rad), r.heldout_shrink_pct, seconds);
  for (const auto& w : c.withheld) {
    for (const auto& [name, v] : w.values) std::printf(" %s=%.4g", name.c_str(), v.value);
  }
  std::printf(" | fitted");
  for (const auto& s : r.selected) {
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      std::printf(" %s=%.4g", s.candidate.params[i].name.c_str(), s.values[i]);
    }
  }
  std::printf(" | free swing off the model's mode %.3f deg | tip compliance %.2g, %.2g s^2, "
              "%.4f deg (%.2f noise) | joints %.2f -> %.2f floors ]\n",
              rad_to_deg(r.free_swing_off_mode_rad), r.tip_compliance_s2[0], r.tip_compliance_s2[1],
              rad_to_deg(r.tip_compliance_swing_rad),
              r.noise_rms_rad > 0.0 ? r.tip_compliance_swing_rad / r.noise_rms_rad : 0.0,
              r.heldout_joint_rms_before_floors, r.heldout_joint_rms_after_floors);
  std::fflush(stdout);
}

struct Tally {
  int right{0}, total{0};
  void add(bool ok) {
    right += ok;
    ++total;
  }
  std::string text() const { return std::to_string(right) + "/" + std::to_string(total); }
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  const Args args = parse(argc, argv);
  const CraneModel nominal = args.servo ? paper_servo_model() : paper_ideal_model();
  std::map<std::string, std::map<std::string, Tally>> singles;  // effect -> axis -> tally
  std::map<CaseKind, Tally> kinds;
  std::vector<double> shrinks;
  for (const DiagnosisCase& c : testing::diagnosis_cases(nominal, args.trials, args.seed, args.runs)) {
    if (!args.only.empty() && c.name.find(args.only) == std::string::npos) continue;
    const auto runs = testing::synthetic_runs(c.truth, c.spec);
    const auto t0 = std::chrono::steady_clock::now();
    const DiagnosisReport r = diagnose(c.nominal, runs);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const bool right = testing::verdict_right(c, r);
    print_case(c, r, right, seconds);
    kinds[c.kind].add(right);
    if (c.kind == CaseKind::single) {
      const auto& e = c.expected.front();
      singles[effect_name(e.effect)][e.axis ? axis_name(*e.axis) : "payload/sensor"].add(right);
    }
    if (!c.expected.empty()) shrinks.push_back(r.heldout_shrink_pct);
  }

  const char* cols[] = {"slew", "luff", "hoist", "payload/sensor"};
  std::printf("\n| true effect \\ axis | slew | luff | hoist | payload/sensor |\n|---|---|---|---|---|\n");
  for (const auto& [effect, row] : singles) {
    std::printf("| %s |", effect.c_str());
    for (const char* col : cols) {
      const auto it = row.find(col);
      std::printf(" %s |", it == row.end() ? "" : it->second.text().c_str());
    }
    std::printf("\n");
  }
  Tally library;
  for (CaseKind k : {CaseKind::single, CaseKind::pair, CaseKind::missing_mechanism}) {
    library.right += kinds[k].right;
    library.total += kinds[k].total;
  }
  std::printf("\n| cases | right |\n|---|---|\n");
  for (const auto& [kind, t] : kinds) std::printf("| %s | %s |\n", testing::case_kind_name(kind), t.text().c_str());
  std::printf("| in-library (single, pair, missing mechanism) | %s (%.1f %%) |\n", library.text().c_str(),
              library.total ? 100.0 * library.right / library.total : 0.0);
  std::printf("\nmedian held-out shrink over %zu in-library cases: %.1f %%\n", shrinks.size(), median(shrinks));
  return 0;
}
