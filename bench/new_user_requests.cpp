// `new_user_requests`: the requests a new user of min_time tries first (issue list of
// docs/optimizer.md, "What a new user sees"), each with the bounds that list used and without
// one, on the paper's servo model with default options. Prints the table of docs/optimizer.md:
// duration, the yardstick Y, feasibility (or the first tolerance missed), residual, held joint
// errors and evaluations.
//
//   new_user_requests        (scripts/new_user_requests.sh builds and runs it)
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "swingfree/plan/optimizer.hpp"
#include "swingfree/sim/units.hpp"

namespace {

using namespace swingfree;

struct Request {
  const char* name;
  double start[3];  // slew deg, luff deg, cable m
  double end[3];
  std::vector<std::optional<double>> bounds_s;
};

}  // namespace

int main() {
  const std::optional<double> none;
  const std::vector<Request> requests = {
      {"slew -60 -> 60 (luff 45, 1 m)", {-60, 45, 1.0}, {60, 45, 1.0}, {none}},
      {"(-30, 40, 1.0) -> (25, 60, 1.0)", {-30, 40, 1.0}, {25, 60, 1.0}, {7.0, 10.0, none}},
      {"(10, 30, 1.0) -> (10, 70, 1.0), luff only", {10, 30, 1.0}, {10, 70, 1.0}, {8.0, none}},
      {"(0, 50, 1.0) -> (90, 50, 1.0), slew only", {0, 50, 1.0}, {90, 50, 1.0}, {12.0, none}},
      {"(0, 45, 1.2) -> (30, 55, 0.8), hoisting", {0, 45, 1.2}, {30, 55, 0.8}, {10.0, none}},
      {"(0, 45, 1.0) -> (20, 45, 1.0)", {0, 45, 1.0}, {20, 45, 1.0}, {5.0, none}},
      {"paper case (0, 65) -> (40, 35)", {0, 65, 1.0}, {40, 35, 1.0}, {5.0, 6.0, 8.0, none}},
  };
  std::printf("requests a new user tries first, default options, %s\n\n", kSolverVersion);
  std::printf("| request (slew, luff, cable) | bound | duration | Y | feasible | "
              "residual (of peak) | held slew / luff | evaluations |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const Request& q : requests) {
    for (const std::optional<double>& bound : q.bounds_s) {
      ManeuverRequest r;
      r.start = {deg_to_rad(q.start[0]), deg_to_rad(q.start[1]), q.start[2]};
      r.end = {deg_to_rad(q.end[0]), deg_to_rad(q.end[1]), q.end[2]};
      r.max_duration_s = bound;
      const ManeuverResult res = optimize(r);
      const std::string bound_text =
          bound ? std::to_string(static_cast<int>(*bound)) + " s" : "none";
      const std::string verdict =
          res.solver.feasible ? "yes" : "no: " + res.solver.violations.front();
      std::printf("| %s | %s | %.2f s | %.2f s | %s | %.2f %% | %.3f° / %.3f° | %d |\n", q.name,
                  bound_text.c_str(), res.duration_s, duration_yardstick_s(r), verdict.c_str(),
                  res.metrics_servo.residual_of_peak_pct,
                  rad_to_deg(res.metrics_servo.held_joint_error[0]),
                  rad_to_deg(res.metrics_servo.held_joint_error[1]), res.solver.evaluations);
    }
  }
  return 0;
}
