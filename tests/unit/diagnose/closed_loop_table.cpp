// diagnosis_closed_loop: the closed-loop table of docs/diagnosis.md. Per case of closed_loop.hpp:
// the verdict, then the nominal model's and the calibrated model's plans flown on the true crane
// (the independent engine with the effect): residual swing in % of the larger swing peak and the
// larger held slew / luff error. scripts/closed_loop.sh runs it.
//
// Usage: diagnosis_closed_loop [SUBSTRING]   (only the cases whose name contains it)
#include <cstdio>
#include <string>

#include "closed_loop.hpp"
#include "swingfree/api/diagnosis_json.hpp"

using namespace swingfree;

namespace {

void print_plan(const char* label, const testing::FlownPlan& p) {
  std::printf("  %-10s %5.2f s%s: residual %6.2f %%, held joints %.3f deg\n", label, p.duration_s,
              p.feasible ? "" : " (infeasible on its model)", p.on_truth.residual_of_peak_pct,
              p.held_joint_error_deg());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";
  for (const testing::ClosedLoopCase& c : testing::closed_loop_cases()) {
    if (c.name.find(only) == std::string::npos) continue;
    const testing::ClosedLoopResult r = testing::run_closed_loop(c);
    std::printf("%s: %s\n  %s\n", c.name.c_str(), c.effect.c_str(),
                api::diagnosis_summary(r.report).c_str());
    print_plan("nominal", r.nominal_plan);
    print_plan("calibrated", r.calibrated_plan);
    std::fflush(stdout);
  }
  return 0;
}
