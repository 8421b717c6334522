#include "shaped_family.hpp"

#include <algorithm>
#include <cmath>

#include "swingfree/plan/plan_encoding.hpp"
#include "swingfree/sim/payload.hpp"

namespace swingfree::detail {

namespace {

// Unknowns per moving axis (see shaped_family.hpp); the coast speed fraction is the last.
constexpr int kPerAxis = 6;
constexpr int kSpeedSlot = 5;
// Residual row of the coast speed fraction u per axis: kSpeedPull (1 - u), in tolerance units.
constexpr double kSpeedPull = 0.3;
// Residual row of the hold h: kHoldPull h / T, T the longest period.
constexpr double kHoldPull = 0.3;
// Slowest coast speed the solve may choose, as a fraction of the largest one.
constexpr double kMinSpeedFraction = 0.3;

}  // namespace

ShapedFamily::ShapedFamily(const ManeuverRequest& r)
    : r_(r), axes_(axis_setups(r)), ramp_s_(level_ramp_s(r)) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (axes_[i].active) active_.push_back(i);
  }
}

// Cable length at time t of a plan whose hoist moves at its speed limit (seed timing only).
double ShapedFamily::cable_at(double t_s, double hoist_end_s) const {
  const double d = r_.end.cable_m - r_.start.cable_m;
  if (d == 0.0 || hoist_end_s <= 0.0) return r_.start.cable_m;
  return r_.start.cable_m + d * std::clamp(t_s / hoist_end_s, 0.0, 1.0);
}

// Speed steps shaped for the linear pendulum: both levels 1/2, each half a period at the cable
// length the swing has then; commanded distance with the dead-zone shortfall.
std::vector<double> ShapedFamily::seed(double fraction) const {
  const AxisSetup& hoist = axes_[static_cast<int>(Axis::hoist)];
  const double hoist_end =
      hoist.active ? std::abs(hoist.requested) / (fraction * hoist.speed_limit) : 0.0;
  std::vector<double> x;
  for (int i : active_) {
    const AxisSetup& s = axes_[i];
    const double travel = std::abs(s.requested) / (fraction * s.speed_limit);
    const double first = 0.5 * pendulum_period_s(r_.model.geometry, cable_at(0.0, hoist_end));
    const double last =
        0.5 * pendulum_period_s(r_.model.geometry, cable_at(travel + first, hoist_end));
    const double shortfall = dead_zone_shortfall(r_, static_cast<Axis>(i), s.requested);
    x.insert(x.end(), {0.5, first, 0.5, last, s.requested + shortfall, 1.0});
  }
  x.push_back(0.0);  // hold
  return x;
}

// The plan of unknowns x: the coast speed is fraction of the limit, lowered for short moves so
// that the coast lasts at least a ramp.
ManeuverPlan ShapedFamily::plan_at(const std::vector<double>& x, double fraction) const {
  ManeuverPlan plan;
  for (int i = 0; i < kAxisCount; ++i) {
    plan.axis[i].active = axes_[i].active;
    plan.axis[i].requested_distance = axes_[i].requested;
  }
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const int i = active_[k];
    const double* p = x.data() + kPerAxis * k;
    ShapedStep s;
    s.ramp_s = ramp_s_;
    s.first_level = std::clamp(p[0], 0.0, 1.0);
    s.first_s = std::max(p[1], ramp_s_);
    s.last_level = std::clamp(p[2], 0.0, 1.0);
    s.last_s = std::max(p[3], ramp_s_);
    s.distance = p[4];
    const double fit = std::abs(s.distance) /
                       (s.first_level * s.first_s + s.last_level * s.last_s + ramp_s_);
    s.speed = fraction * std::clamp(p[kSpeedSlot], kMinSpeedFraction, 1.0) *
              std::min(axes_[i].speed_limit, fit);
    plan.axis[i].basis = Basis::shaped_step;
    plan.axis[i].shaped = s;
  }
  // The hold follows the axis that ends last.
  int last = active_.front();
  for (int i : active_) {
    if (plan.axis[i].shaped.tf_s() > plan.axis[last].shaped.tf_s()) last = i;
  }
  plan.axis[last].shaped.hold_s = std::max(0.0, x.back());
  return plan;
}

double ShapedFamily::unknown_scale(std::size_t j) const {
  if (j == kPerAxis * active_.size()) return 0.05 * longest_period_s(r_);  // hold
  const int slot = static_cast<int>(j % kPerAxis);
  if (slot == 4) return axes_[active_[j / kPerAxis]].tolerance;
  if (slot == 0 || slot == 2 || slot == kSpeedSlot) return 0.05;
  return 0.02 * longest_period_s(r_);
}

bool ShapedFamily::starts_at_upper_bound(std::size_t j) const {
  return j < kPerAxis * active_.size() && j % kPerAxis == kSpeedSlot;
}

// Weak pulls towards the fastest coast and the shortest hold: among plans that meet the
// tolerances, the solve prefers the shorter.
std::vector<double> ShapedFamily::pulls(const std::vector<double>& x) const {
  std::vector<double> rows;
  for (std::size_t k = 0; k < active_.size(); ++k) {
    rows.push_back(kSpeedPull * (1.0 - x[kPerAxis * k + kSpeedSlot]));
  }
  rows.push_back(kHoldPull * std::max(0.0, x.back()) / longest_period_s(r_));
  return rows;
}

}  // namespace swingfree::detail
