// Maneuvers the optimizer plans on the core's model, flown on the independent engine (its own
// formulation, drive chain, RK 3/8 at 0.8 ms across knots): they must meet the same tolerances
// there, residual swing within 1 % of the peak and joints held within 0.1 deg and 2 mm. This is
// the margin a plan needs for a crane that is not exactly the model. The cases include long
// slews whose servo error is drained by spikes beyond the saturated speed, the part of a plan
// that leans hardest on the servo model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "independent_crane/flown_metrics.hpp"
#include "swingfree/plan/optimizer.hpp"
#include "swingfree/plan/plan_evaluation.hpp"
#include "swingfree/sim/units.hpp"

namespace independent_crane {
namespace {

using namespace swingfree;

// A boom configuration in user units.
StartConfiguration at(double slew_deg, double luff_deg, double cable_m) {
  return {deg_to_rad(slew_deg), deg_to_rad(luff_deg), cable_m};
}

TEST(PlansFlownOnTheIndependentEngine, MeetTheirTolerancesThere) {
  struct Case {
    const char* name;
    StartConfiguration start, end;
  };
  const Case cases[] = {
      {"paper case", at(0.0, 65.0, 1.0), at(40.0, 35.0, 1.0)},
      {"slew 120 deg", at(0.0, 50.0, 1.0), at(120.0, 50.0, 1.0)},
      {"slew -60 -> 60 deg", at(-60.0, 45.0, 1.0), at(60.0, 45.0, 1.0)},
      {"three axes, long slew", at(-128.89, 66.01, 0.87), at(-286.63, 62.06, 0.85)},
      {"luff 30 -> 70 deg", at(10.0, 30.0, 1.0), at(10.0, 70.0, 1.0)},
      {"hoisting", at(0.0, 45.0, 1.2), at(30.0, 55.0, 0.8)},
      {"2 deg slew", at(158.09, 65.60, 1.22), at(160.09, 65.60, 1.22)},
      // Slews alone, the luff going out and back (slew_luff_pulses.hpp).
      {"slew 20 deg", at(0.0, 45.0, 1.0), at(20.0, 45.0, 1.0)},
      {"slew -40 deg, 0.57 m", at(55.64, 54.57, 0.57), at(14.81, 54.57, 0.57)},
      // A wide luff move, seeded in its own geometry.
      {"luff 23 -> 78 deg, 1.24 m", at(-40.0, 23.35, 1.24), at(-40.0, 77.59, 1.24)},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    ManeuverRequest r;
    r.start = c.start;
    r.end = c.end;
    const ManeuverResult res = optimize(r);
    ASSERT_TRUE(res.solver.feasible) << res.solver.stop_reason;
    const ManeuverMetrics m = metrics_on_engine(Crane{r.model}, r, res.plan);
    ASSERT_TRUE(m.completed);
    std::printf("%-22s %6.2f s: residual %.2f %% of the peak (core %.2f %%), held slew %.3f deg "
                "luff %.3f deg cable %.4f m\n",
                c.name, res.duration_s, m.residual_of_peak_pct,
                res.metrics_servo.residual_of_peak_pct, rad_to_deg(m.held_joint_error[0]),
                rad_to_deg(m.held_joint_error[1]), m.held_joint_error[2]);
    for (const std::string& v : tolerance_violations(r, m, r.start.cable_m)) ADD_FAILURE() << v;
  }
}

}  // namespace
}  // namespace independent_crane
