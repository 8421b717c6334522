// Shaped speed steps (shaped_step.hpp) as a min_time family: per moving axis the first level,
// first step length, last level, last step length, commanded distance and coast speed (a fraction
// of the largest one, at most 1), then one hold after the last axis' fall. Seeded as the
// two-impulse zero-vibration shaper at the cable length of each step.
#pragma once

#include "solve_family.hpp"

namespace swingfree::detail {

class ShapedFamily final : public SolveFamily {
 public:
  explicit ShapedFamily(const ManeuverRequest& r);
  const char* name() const override { return "shaped steps"; }
  std::vector<double> seed(double fraction) const override;
  ManeuverPlan plan_at(const std::vector<double>& x, double fraction) const override;
  double unknown_scale(std::size_t j) const override;
  bool starts_at_upper_bound(std::size_t j) const override;
  std::vector<double> pulls(const std::vector<double>& x) const override;

 private:
  double cable_at(double t_s, double hoist_end_s) const;

  const ManeuverRequest& r_;
  std::array<AxisSetup, kAxisCount> axes_{};
  std::vector<int> active_;
  double ramp_s_{kMinRamp_s};
};

}  // namespace swingfree::detail
