#include "closed_loop.hpp"

#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>

#include "independent_crane/flown_metrics.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/plan/optimizer.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::testing {

namespace {

StartConfiguration at(double slew_deg, double luff_deg, double cable_m) {
  return {deg_to_rad(slew_deg), deg_to_rad(luff_deg), cable_m};
}

// A case of the servo crane with one effect switched on by `apply`.
template <class Apply>
ClosedLoopCase servo_case(std::string name, std::string effect, std::uint32_t seed, Apply apply) {
  ClosedLoopCase c;
  c.name = std::move(name);
  c.effect = std::move(effect);
  c.nominal = paper_servo_model();
  c.truth.model = c.nominal;
  apply(c.truth.model, c.spec);
  c.spec.runs = 4;
  c.spec.seed = seed;
  c.request = paper_maneuver();
  return c;
}

FlownPlan plan_and_fly(const ClosedLoopCase& c, const CraneModel& model) {
  ManeuverRequest r = c.request;
  r.model = model;
  const ManeuverResult res = optimize(r);
  FlownPlan f;
  f.feasible = res.solver.feasible;
  f.duration_s = res.duration_s;
  f.on_truth = independent_crane::metrics_on_engine(c.truth, r, res.plan);
  return f;
}

}  // namespace

double FlownPlan::held_joint_error_deg() const {
  return rad_to_deg(std::max(on_truth.held_joint_error[0], on_truth.held_joint_error[1]));
}

ManeuverRequest paper_maneuver() {
  ManeuverRequest r;
  r.start = at(0.0, 65.0, 1.0);
  r.end = at(40.0, 35.0, 1.0);
  return r;
}

std::vector<ClosedLoopCase> closed_loop_cases() {
  std::vector<ClosedLoopCase> out;
  out.push_back(servo_case("motor_lag(slew)", "slew motor time constant 0.2 s (nominal 0.01 s)",
                           11, [](CraneModel& m, SyntheticSpec&) {
                             m.actuators.of(Axis::slew).tau_s = 0.2;
                           }));
  out.push_back(servo_case("transport_delay(slew)", "slew transport delay 0.2 s", 17,
                           [](CraneModel& m, SyntheticSpec&) {
                             m.effects.of(Axis::slew).transport_delay_s = 0.2;
                           }));
  // Every run drives the slew past its saturated speed, 7.7 deg/s at these limits.
  out.push_back(servo_case("speed_saturation(slew)",
                           "slew amplifier limits +-6 V (nominal +-10 V)", 12,
                           [](CraneModel& m, SyntheticSpec& s) {
                             m.actuators.of(Axis::slew).v_max_V = 6.0;
                             m.actuators.of(Axis::slew).v_min_V = -6.0;
                             s.min_peak_rate[0] = deg_to_rad(12.0);
                           }));
  out.push_back(servo_case("cable_length", "cable 0.15 m longer than measured", 13,
                           [](CraneModel& m, SyntheticSpec&) {
                             m.effects.cable_length_offset_m = 0.15;
                           }));
  out.push_back(servo_case("swing_damping", "swing damping 0.3 1/s", 14,
                           [](CraneModel& m, SyntheticSpec&) {
                             m.effects.swing_damping_per_s = 0.3;
                           }));
  ClosedLoopCase sensor = servo_case("sensor_offset", "swing sensor offsets 1 deg, -1.5 deg", 15,
                                     [](CraneModel& m, SyntheticSpec&) {
                                       m.effects.sensor_offset_tangential_rad = deg_to_rad(1.0);
                                       m.effects.sensor_offset_radial_rad = deg_to_rad(-1.5);
                                     });
  sensor.nominal_plan_fails = false;
  out.push_back(sensor);

  // The paper's story: its servo crane against ideal actuators, every run saturating the slew.
  ClosedLoopCase paper;
  paper.name = "servo crane vs ideal nominal, min_time";
  paper.effect = "the paper's servo (Table 2, N = 100/100/10) against ideal actuators";
  paper.nominal = paper_ideal_model();
  paper.truth.model = paper_servo_model();
  paper.spec.runs = 4;
  paper.spec.seed = 16;
  paper.spec.min_peak_rate[0] = deg_to_rad(15.0);
  paper.request = paper_maneuver();
  out.push_back(paper);
  // The same with the paper's objective (Method 2, 4.7 s), which scores the swing only.
  paper.name = "servo crane vs ideal nominal, residual 4.7 s";
  paper.request.objective = Objective::residual;
  paper.request.max_duration_s = 4.7;
  paper.holds_joints = false;
  out.push_back(paper);
  return out;
}

ClosedLoopResult run_closed_loop(const ClosedLoopCase& c) {
  ClosedLoopResult out;
  out.report = diagnose(c.nominal, synthetic_runs(c.truth, c.spec));
  // Exactly what `swingfree diagnose --calibrated-model` writes, read back as any model file is.
  out.calibrated = api::model_from_text(api::model_to_json(out.report.calibrated_model).dump(2));
  out.nominal_plan = plan_and_fly(c, c.nominal);
  out.calibrated_plan = plan_and_fly(c, out.calibrated);
  return out;
}

}  // namespace swingfree::testing
