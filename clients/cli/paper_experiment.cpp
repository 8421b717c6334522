#include "paper_experiment.hpp"

#include "swingfree/sim/units.hpp"

namespace swingfree::cli {

const std::array<ExperimentCase, 4>& paper_experiment_cases() {
  // Seed paper Tables 4-7 (the text calls Table 6 "Table 5" once; the numbers are these).
  static const std::array<ExperimentCase, 4> cases = {{
      {"method1_ideal", "Method 1, optimized on ideal actuators", Saturation::avoid, false,
       {5, 4, 5, 5.88, {3.19, 1.93, 5.88}, {2.84, 1.46, 5.31}, 1.56, 1.74}},
      {"method1_servo", "Method 1, optimized on the servo model", Saturation::avoid, true,
       {6, 4, 5, 5.78, {3.46, 1.99, 5.78}, {2.39, 1.69, 5.36}, 0.24, 0.64}},
      {"method2_ideal", "Method 2, optimized on ideal actuators", Saturation::allowed, false,
       {7, 6, 7, 4.56, {1.67, 1.92, 4.56}, {1.84, 1.68, 4.04}, 75.2, 35.7}},
      {"method2_servo", "Method 2, optimized on the servo model", Saturation::allowed, true,
       {8, 6, 7, 4.66, {1.73, 2.58, 4.66}, {1.59, 1.28, 3.47}, 1.25, 0.96}},
  }};
  return cases;
}

ManeuverRequest experiment_request(const ExperimentCase& c) {
  ManeuverRequest r;
  r.start = {0.0, deg_to_rad(65.0), 1.0};
  r.end = {deg_to_rad(40.0), deg_to_rad(35.0), 1.0};
  r.model = c.optimized_on_servo ? paper_servo_model() : paper_ideal_model();
  r.objective = Objective::residual;
  r.saturation = c.saturation;
  r.max_duration_s =
      c.saturation == Saturation::avoid ? kMethod1MaxDuration_s : kMethod2MaxDuration_s;
  return r;
}

ManeuverPlan paper_plan(const ExperimentCase& c) {
  const ManeuverRequest r = experiment_request(c);
  ManeuverPlan plan;
  for (Axis a : {Axis::slew, Axis::luff}) {
    const std::array<double, 3>& p = a == Axis::slew ? c.paper.slew : c.paper.luff;
    AxisManeuver& m = plan.of(a);
    m.active = true;
    m.requested_distance = joint_value(r.end, a) - joint_value(r.start, a);
    m.profile = BangCoastBang{p[0], p[1], p[2], m.requested_distance};
  }
  return plan;
}

}  // namespace swingfree::cli
