// min_time in a command family (solve_family.hpp): per coast speed, fastest first, the family's
// seed solved with the nonlinear crane in the loop so that the residual swing vanishes and each
// joint holds its target (a damped Gauss-Newton solve on swing samples after tf, the joints'
// mid-hold error and creep), then shortened by a continuation on the duration. The first coast
// speed that meets the tolerances wins; where the search waits for the servos' slow mode
// (slow_mode_hold.hpp) coasts also come with a hold, ordered by their seeds' durations.
// Method: docs/optimizer.md.
#pragma once

#include <functional>
#include <string>

#include "solve_family.hpp"

namespace swingfree::detail {

struct FamilySearchOutcome {
  bool feasible{false};  // the plan meets every tolerance on every design cable length
  ManeuverPlan plan;     // the best plan found (feasible or not)
  double worst_ratio{0.0};  // its largest constraint ratio (tolerance units)
  std::string stop_reason;
};

// How a search treats the servos' slow mode on the servo model (slow_mode_hold.hpp): `ignore`
// where drain spikes drain the error; `skip` leaves out the coasts whose seeds' joints would
// creep across the hold window beyond kHopelessCreep (a later family waits for them; the pulses'
// seeds come back against the move there under `saturation: avoid`, return_leg.hpp); `wait`
// also tries coasts with the hold they need, in the order of their seeds' durations (the shaped
// steps under `saturation: avoid`, and a family without drain spikes).
enum class SlowMode { ignore, skip, wait };

// joint_row_weight weighs each joint's two residual rows (its mid-hold error and creep, in
// tolerances) against the swing samples (2 x 16 per design cable, in tolerances). A solution
// meets every tolerance whatever the weight; the path to it differs: at weight 1 the swing
// samples outweigh the joints, and a solve that trades the slew's creep against the swing can
// settle with the creep a little beyond its tolerance, where a heavier weight leads elsewhere.
//
// exhaustive: every coast speed is tried (the last family of a request); otherwise the slower
// ones stop once they bring no progress. A feasible plan no longer than good_enough_s spares the
// family's other seeds at its coast speed. count_evaluation is called before every simulation
// of a plan; false stops the search (cancellation or an exhausted budget).
FamilySearchOutcome family_min_time(const ManeuverRequest& r, const SolveFamily& family,
                                    bool exhaustive, SlowMode slow_mode,
                                    double joint_row_weight, double good_enough_s,
                                    const std::function<bool()>& count_evaluation);

}  // namespace swingfree::detail
