// Shaped speed steps (shaped_step.hpp) as a min_time family: per moving axis the first level,
// first step length, last level, last step length, commanded distance and coast speed (a fraction
// of the largest one, at most 1), then one hold after the last axis' fall. Seeded as the
// two-impulse zero-vibration shaper at the cable length of each step. An axis whose servo would
// end its step with a position error beyond its rest band gets drain spikes (drain_spike.hpp),
// their areas two more unknowns after the hold; such an axis' plan is the rate history of its
// step and spikes.
#pragma once

#include "drain_spike.hpp"
#include "solve_family.hpp"
#include "swingfree/sim/shaped_step.hpp"

namespace swingfree::detail {

class ShapedFamily final : public SolveFamily {
 public:
  // split: how the seeds share a drain between the spikes; drain false: no axis gets drain
  // spikes (the plan that waits for the servos' slow mode).
  ShapedFamily(const ManeuverRequest& r, DrainSplit split, bool drain = true);
  const char* name() const override { return "shaped steps"; }
  std::vector<double> seed(double fraction) const override;
  ManeuverPlan plan_at(const std::vector<double>& x, double fraction) const override;
  // The latest shaped step's end plus the hold (drain spikes follow it on the sample grid).
  double pinned_duration_s(const std::vector<double>& x, double fraction) const override;
  std::size_t hold_index(const std::vector<double>& x) const override;
  double unknown_scale(std::size_t j) const override;
  bool starts_at_upper_bound(std::size_t j) const override;
  std::vector<double> pulls(const std::vector<double>& x) const override;
  bool seeded_drain_spikes() const override { return !drained_.empty(); }

 private:
  double cable_at(double t_s, double hoist_end_s) const;
  std::vector<double> seed_steps(double fraction) const;
  ShapedStep step_of(const double* p, int i, double fraction) const;
  std::optional<DrainSeed> drain_seed(const std::vector<double>& x, std::size_t k,
                                      double fraction) const;

  const ManeuverRequest& r_;
  std::array<AxisSetup, kAxisCount> axes_{};
  std::vector<int> active_;
  double ramp_s_{kMinRamp_s};
  // The hold stays within the request's own time horizon: a solve step cannot send it, and
  // every later simulation, far out.
  double horizon_s_{0.0};
  DrainSpikes drains_;
  std::vector<int> drained_;  // indices into active_ of the axes that drain
};

}  // namespace swingfree::detail
