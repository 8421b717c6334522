// The seed paper's test maneuver (slew 0 -> 40 deg, luff 65 -> 35 deg, 1 m cable) as a request
// of the paper's own problem (residual objective, bang-coast-bang), shared by the optimizer tests.
#pragma once

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::test {

inline ManeuverRequest paper_case(const CraneModel& model, Saturation saturation,
                                  double max_duration_s) {
  ManeuverRequest r;
  r.start = {0.0, deg_to_rad(65.0), 1.0};
  r.end = {deg_to_rad(40.0), deg_to_rad(35.0), 1.0};
  r.model = model;
  r.objective = Objective::residual;
  r.saturation = saturation;
  r.max_duration_s = max_duration_s;
  return r;
}

// The bounds under which the paper's durations reproduce: Method 1 ~5.8 s, Method 2 ~4.6 s.
inline constexpr double kMethod1MaxDuration_s = 5.9;
inline constexpr double kMethod2MaxDuration_s = 4.7;

}  // namespace swingfree::test
