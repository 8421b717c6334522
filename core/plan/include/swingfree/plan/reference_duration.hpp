// The speed-limited optimum: the shortest swing-free rest-to-rest move of a linear pendulum whose
// suspension point only has a speed limit (docs/optimizer.md, "Reference duration"). It is the
// physical limit a plan's duration is measured against, not a plan the crane flies: the servo's
// finite acceleration, dead-zone and the coupled nonlinear swing are left out.
#pragma once

#include <vector>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree {

// The cable during the move: from start_m to end_m at a constant speed from t = 0 (the hoist at
// its speed limit), then constant. start_m == end_m is a fixed cable.
struct CableRamp {
  double start_m{1.0};
  double end_m{1.0};
  double speed_m_s{0.0};
  double length_at_m(double t_s) const;
};

// One axis' optimum: rate fractions u_k in [0, 1] of the speed limit, piecewise constant on equal
// intervals of [0, duration_s], travelling travel_s (the distance over the speed limit) and
// leaving the linear pendulum at rest.
struct SpeedLimitedOptimum {
  double duration_s{0.0};
  double interval_s{0.0};
  std::vector<double> rate_fraction;
};

// The speed-limited optimum of one axis: the shortest duration for which a rate history between 0
// and the speed limit travels `travel_s` (distance / speed limit, s) with no residual swing of the
// linear pendulum on `cable`. A linear program per duration (maximize the travel subject to zero
// final swing angle and rate), solved through its two-variable dual, and a root bracket on the
// duration to within `resolution_s`; the rate history travels `travel_s` to within 1e-6 of it.
// Rates are piecewise constant on `intervals` equal steps, so the result is at most about one
// step above the continuous optimum.
SpeedLimitedOptimum speed_limited_optimum(double travel_s, const CableRamp& cable,
                                          double gravity_mps2, int intervals = 600,
                                          double resolution_s = 1e-3);

// A full-speed run of an optimum's rate history, s.
struct FullSpeedRun {
  double start_s{0.0};
  double end_s{0.0};
};

// The full-speed runs of an optimum's rate history; a partial interval at a run's edge shortens
// the run by what it lacks, so the runs keep the travel.
std::vector<FullSpeedRun> full_speed_runs(const SpeedLimitedOptimum& opt);

// The request's reference duration: the longest of the moving axes' speed-limited optima, the
// hoist travelling at its speed limit from t = 0 (which sets the cable for slew and luff) and
// taking its own travel time. Speed limits are the saturated joint speeds (kLinearRangeFraction
// of them under Saturation::avoid), also for ideal actuators.
double reference_duration_s(const ManeuverRequest& r);

}  // namespace swingfree
