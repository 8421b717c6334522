// min_time over shaped speed steps (shaped_step.hpp): per moving axis a speed step shaped for
// the linear pendulum, then its levels, level lengths and commanded distance solved with the
// nonlinear crane in the loop so that the residual swing vanishes and each joint holds its
// target (a damped Gauss-Newton solve on swing samples after tf). The coast speed is the largest fraction of the
// speed limit at which the solve meets the tolerances. Method: docs/optimizer.md.
#pragma once

#include <functional>
#include <string>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::detail {

struct ShapedSearchOutcome {
  bool feasible{false};  // the plan meets every tolerance on every design cable length
  ManeuverPlan plan;     // the best plan found (feasible or not)
  std::string stop_reason;
};

// count_evaluation is called before every simulation of a plan; false stops the search
// (cancellation or an exhausted budget).
ShapedSearchOutcome shaped_min_time(const ManeuverRequest& r,
                                    const std::function<bool()>& count_evaluation);

}  // namespace swingfree::detail
