// A plan of the core's optimizer flown on the independent engine and measured by the core's own
// metric definitions (MetricsSink): what the plan does on a crane that is not the model it was
// optimized on.
#pragma once

#include "independent_crane/crane.hpp"
#include "swingfree/plan/maneuver.hpp"
#include "swingfree/plan/metrics.hpp"

namespace independent_crane {

// The plan flown on `crane` from the request's start with an exact logger, measured against the
// request's end and tolerances: residual swing over the residual window, joints held from one
// slowest period after the command end (as the optimizer holds them). The window and the rest
// direction are the crane's own (its cable, its wind); the swing is the load's, without the
// crane's swing sensor effects.
swingfree::ManeuverMetrics metrics_on_engine(const Crane& crane,
                                             const swingfree::ManeuverRequest& r,
                                             const swingfree::ManeuverPlan& plan);

}  // namespace independent_crane
