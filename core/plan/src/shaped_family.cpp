#include "shaped_family.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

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

ShapedFamily::ShapedFamily(const ManeuverRequest& r, DrainSplit split, bool drain)
    : r_(r), axes_(axis_setups(r)), ramp_s_(level_ramp_s(r)), horizon_s_(own_time_horizon_s(r)),
      drains_(r, split) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (axes_[i].active) active_.push_back(i);
  }
  if (!drain) return;
  // The axes that drain: those whose fastest seed needs it; slower coasts keep the unknown.
  const std::vector<double> fastest = seed_steps(1.0);
  for (std::size_t k = 0; k < active_.size(); ++k) {
    if (drain_seed(fastest, k, 1.0)) drained_.push_back(static_cast<int>(k));
  }
}

// Cable length at time t of a plan whose hoist moves at its speed limit (seed timing only).
double ShapedFamily::cable_at(double t_s, double hoist_end_s) const {
  const double d = r_.end.cable_m - r_.start.cable_m;
  if (d == 0.0 || hoist_end_s <= 0.0) return r_.start.cable_m;
  return r_.start.cable_m + d * std::clamp(t_s / hoist_end_s, 0.0, 1.0);
}

// Speed steps shaped for the linear pendulum: both levels 1/2, each half a period at the cable
// length the swing has then; commanded distance with the dead-zone shortfall. Then the hold.
std::vector<double> ShapedFamily::seed_steps(double fraction) const {
  const AxisSetup& hoist = axes_[static_cast<int>(Axis::hoist)];
  const double hoist_speed = coast_fraction(Axis::hoist, fraction) * hoist.speed_limit;
  const double hoist_end = hoist.active ? std::abs(hoist.requested) / hoist_speed : 0.0;
  std::vector<double> x;
  for (int i : active_) {
    const AxisSetup& s = axes_[i];
    const double travel =
        std::abs(s.requested) / (coast_fraction(static_cast<Axis>(i), fraction) * s.speed_limit);
    const double first = 0.5 * pendulum_period_s(r_.model.geometry, cable_at(0.0, hoist_end));
    const double last =
        0.5 * pendulum_period_s(r_.model.geometry, cable_at(travel + first, hoist_end));
    const double shortfall = dead_zone_shortfall(r_, static_cast<Axis>(i), s.requested);
    x.insert(x.end(), {0.5, first, 0.5, last, s.requested + shortfall, 1.0});
  }
  x.push_back(0.0);  // hold
  return x;
}

// The shaped steps, then two drain spike areas (in seconds at the speed limit) per draining
// axis; each such step commands the distance its spikes leave the joint at.
std::vector<double> ShapedFamily::seed(double fraction) const {
  std::vector<double> x = seed_steps(fraction);
  for (int k : drained_) {
    const std::optional<DrainSeed> drain = drain_seed(x, k, fraction);
    const double speed = axes_[active_[k]].speed_limit;
    if (drain) x[kPerAxis * k + 4] = drain->commanded;
    x.push_back(drain ? drain->first_area / speed : 0.0);
    x.push_back(drain ? drain->end_area / speed : 0.0);
  }
  return x;
}

// The drain spikes of the k-th active axis' step in x, its commanded distance free.
std::optional<DrainSeed> ShapedFamily::drain_seed(const std::vector<double>& x, std::size_t k,
                                                  double fraction) const {
  const int i = active_[k];
  return drains_.seed(static_cast<Axis>(i), [&](double commanded) {
    std::vector<double> p(x.begin() + kPerAxis * k, x.begin() + kPerAxis * (k + 1));
    p[4] = commanded;
    return step_of(p.data(), i, fraction).to_rate_profile();
  });
}

// Axis i's step from its unknowns p: the coast speed is fraction of the limit, lowered for short
// moves so that the coast lasts at least a ramp.
ShapedStep ShapedFamily::step_of(const double* p, int i, double fraction) const {
  ShapedStep s;
  s.ramp_s = ramp_s_;
  s.first_level = std::clamp(p[0], 0.0, 1.0);
  // Level steps of at most two longest periods (a zero-vibration step is half of one).
  const double longest_step_s = 2.0 * longest_period_s(r_);
  s.first_s = std::clamp(p[1], ramp_s_, longest_step_s);
  s.last_level = std::clamp(p[2], 0.0, 1.0);
  s.last_s = std::clamp(p[3], ramp_s_, longest_step_s);
  s.distance = p[4];
  const double fit =
      std::abs(s.distance) / (s.first_level * s.first_s + s.last_level * s.last_s + ramp_s_);
  // At most the speed that fits: a saturated coast (a fraction beyond 1) of a short move would
  // otherwise end its coast before its first step's ramp, the knots out of order.
  s.speed = std::min(coast_fraction(static_cast<Axis>(i), fraction) *
                         std::clamp(p[kSpeedSlot], kMinSpeedFraction, 1.0) *
                         std::min(axes_[i].speed_limit, fit),
                     fit);
  return s;
}

ManeuverPlan ShapedFamily::plan_at(const std::vector<double>& x, double fraction) const {
  ManeuverPlan plan;
  for (int i = 0; i < kAxisCount; ++i) {
    plan.axis[i].active = axes_[i].active;
    plan.axis[i].requested_distance = axes_[i].requested;
  }
  // A draining axis becomes a rate history: its shaped step and spikes.
  std::array<std::pair<std::vector<double>, std::vector<double>>, kAxisCount> knots;
  std::array<double, kAxisCount> end_s{};
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const int i = active_[k];
    const ShapedStep s = step_of(x.data() + kPerAxis * k, i, fraction);
    plan.axis[i].basis = Basis::shaped_step;
    plan.axis[i].shaped = s;
    end_s[i] = s.tf_s();
  }
  const std::size_t hold_slot = kPerAxis * active_.size();
  for (std::size_t d = 0; d < drained_.size(); ++d) {
    const int i = active_[drained_[d]];
    const RateProfile step = plan.axis[i].shaped.to_rate_profile();
    auto& [t, v] = knots[i];
    t = step.knot_times_s();
    v = step.knot_rates();
    const double speed = axes_[i].speed_limit;
    drains_.add(static_cast<Axis>(i), x[hold_slot + 1 + 2 * d] * speed,
                x[hold_slot + 2 + 2 * d] * speed, &t, &v);
    plan.axis[i].basis = Basis::piecewise_linear;
    end_s[i] = t.back();
  }
  // The hold follows the axis that ends last.
  int last = active_.front();
  for (int i : active_) {
    if (end_s[i] > end_s[last]) last = i;
  }
  const double hold_s = std::clamp(x[hold_slot], 0.0, horizon_s_);
  if (plan.axis[last].basis == Basis::shaped_step) {
    plan.axis[last].shaped.hold_s = hold_s;
  } else {
    knots[last].first.push_back(end_s[last] + hold_s);
    knots[last].second.push_back(0.0);
  }
  for (int k : drained_) {
    const int i = active_[k];
    plan.axis[i].knots =
        on_sample_grid(RateProfile(knots[i].first, knots[i].second), 1.0 / r_.sample_hz);
  }
  return plan;
}

double ShapedFamily::pinned_duration_s(const std::vector<double>& x, double fraction) const {
  double end_s = 0.0;
  for (std::size_t k = 0; k < active_.size(); ++k) {
    end_s = std::max(end_s, step_of(x.data() + kPerAxis * k, active_[k], fraction).tf_s());
  }
  return end_s + std::clamp(x[kPerAxis * active_.size()], 0.0, horizon_s_);
}

std::size_t ShapedFamily::hold_index(const std::vector<double>&) const {
  return kPerAxis * active_.size();
}

double ShapedFamily::unknown_scale(std::size_t j) const {
  if (j == kPerAxis * active_.size()) return 0.05 * longest_period_s(r_);  // hold
  if (j > kPerAxis * active_.size()) return 0.02 * longest_period_s(r_);   // drain spikes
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
  rows.push_back(kHoldPull * std::max(0.0, x[kPerAxis * active_.size()]) / longest_period_s(r_));
  return rows;
}

}  // namespace swingfree::detail
