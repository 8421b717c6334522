#include "pulse_family.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "swingfree/plan/plan_encoding.hpp"
#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/sim/payload.hpp"

namespace swingfree::detail {

namespace {

// Residual row of the hold h: kHoldPull h / T, T the longest period.
constexpr double kHoldPull = 0.3;

struct Pulse {
  double start_s{0.0};
  double end_s{0.0};
};

// The full-speed runs of an optimum's rate history; a partial interval at a run's edge shortens
// the run by what it lacks, so the run keeps the travel.
std::vector<Pulse> runs_of(const SpeedLimitedOptimum& opt) {
  std::vector<Pulse> runs;
  const double h = opt.interval_s;
  bool in_run = false;
  for (std::size_t k = 0; k <= opt.rate_fraction.size(); ++k) {
    const double u = k < opt.rate_fraction.size() ? opt.rate_fraction[k] : 0.0;
    const double t = static_cast<double>(k) * h;
    if (u > 0.0 && !in_run) {
      runs.push_back({t + (1.0 - u) * h, t + h});
      in_run = true;
    } else if (u > 0.0) {
      runs.back().end_s = t + u * h;
    } else {
      in_run = false;
    }
  }
  return runs;
}

// A trapezoidal pulse at `rate` with its ramps centred on start and end; narrower than a ramp it
// becomes a triangle of the same area, 2 ramps wide.
void append_pulse(const Pulse& p, double rate, double ramp_s, std::vector<double>* t,
                  std::vector<double>* v) {
  const double width = std::max(0.0, p.end_s - p.start_s);
  if (width >= ramp_s) {
    t->insert(t->end(), {p.start_s - 0.5 * ramp_s, p.start_s + 0.5 * ramp_s,
                         p.end_s - 0.5 * ramp_s, p.end_s + 0.5 * ramp_s});
    v->insert(v->end(), {0.0, rate, rate, 0.0});
  } else {
    const double centre = 0.5 * (p.start_s + p.end_s);
    t->insert(t->end(), {centre - ramp_s, centre, centre + ramp_s});
    v->insert(v->end(), {0.0, rate * width / ramp_s, 0.0});
  }
}

// The profile as its command samples every sample_s fly it (linear between samples): knots on
// the sample grid wherever the slope changes, and the end at the profile's own. The trapezoids'
// corners fall between samples, and a plan flown with exact corners would not be the one the
// sampled command history delivers.
RateProfile on_sample_grid(const std::vector<double>& t, const std::vector<double>& v,
                           double sample_s) {
  const RateProfile exact(t, v);
  const double end_s = exact.end_time_s();
  std::vector<double> gt, gv;
  const auto keep = [&](double at, double rate) {
    // Drop the middle of three collinear knots.
    const std::size_t n = gt.size();
    if (n >= 2) {
      const double slope_before = (gv[n - 1] - gv[n - 2]) / (gt[n - 1] - gt[n - 2]);
      const double slope_after = (rate - gv[n - 1]) / (at - gt[n - 1]);
      if (std::abs(slope_after - slope_before) <= 1e-12 * (1.0 + std::abs(slope_before))) {
        gt.back() = at;
        gv.back() = rate;
        return;
      }
    }
    gt.push_back(at);
    gv.push_back(rate);
  };
  for (int k = 0; k * sample_s < end_s; ++k) keep(k * sample_s, exact.rate_at(k * sample_s));
  keep(end_s, 0.0);
  return RateProfile(std::move(gt), std::move(gv));
}

}  // namespace

PulseFamily::PulseFamily(const ManeuverRequest& r)
    : r_(r), axes_(axis_setups(r)), ramp_s_(level_ramp_s(r)), horizon_s_(own_time_horizon_s(r)) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (axes_[i].active) active_.push_back(i);
  }
}

std::vector<double> PulseFamily::seed(double fraction) const {
  const AxisSetup& hoist = axes_[static_cast<int>(Axis::hoist)];
  const CableRamp cable{r_.start.cable_m, r_.end.cable_m,
                        hoist.active ? fraction * hoist.speed_limit : 0.0};
  std::vector<double> x;
  std::vector<int> layout;
  for (int i : active_) {
    const AxisSetup& s = axes_[i];
    const Axis a = static_cast<Axis>(i);
    const double commanded = std::abs(s.requested + dead_zone_shortfall(r_, a, s.requested));
    const double travel_s = commanded / (fraction * s.speed_limit);
    // The first ramp starts at t = 0: every pulse is delayed by half a ramp.
    std::vector<Pulse> runs;
    if (a == Axis::hoist) {
      runs = {{0.0, travel_s}};
    } else {
      runs = runs_of(speed_limited_optimum(travel_s, cable, r_.model.geometry.gravity_mps2));
    }
    for (const Pulse& p : runs) x.insert(x.end(), {p.start_s + ramp_s_, p.end_s + ramp_s_});
    layout.push_back(static_cast<int>(runs.size()));
  }
  x.push_back(0.0);  // hold
  pulses_[fraction] = std::move(layout);
  return x;
}

ManeuverPlan PulseFamily::plan_at(const std::vector<double>& x, double fraction) const {
  const std::vector<int>& layout = pulses_.at(fraction);
  ManeuverPlan plan;
  for (int i = 0; i < kAxisCount; ++i) {
    plan.axis[i].active = axes_[i].active;
    plan.axis[i].requested_distance = axes_[i].requested;
  }
  std::size_t j = 0;
  int last = active_.front();
  double last_end_s = 0.0;
  std::array<std::pair<std::vector<double>, std::vector<double>>, kAxisCount> knots;
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const int i = active_[k];
    const double rate = std::copysign(fraction * axes_[i].speed_limit, axes_[i].requested);
    auto& [t, v] = knots[i];
    // In order, ramps apart: a solve step that crosses pulses cannot reorder the knots.
    double earliest_s = ramp_s_;
    for (int p = 0; p < layout[k]; ++p, j += 2) {
      Pulse pulse{std::clamp(x[j], earliest_s, std::max(earliest_s, horizon_s_)), 0.0};
      pulse.end_s = std::clamp(x[j + 1], pulse.start_s, std::max(pulse.start_s, horizon_s_));
      append_pulse(pulse, rate, ramp_s_, &t, &v);
      earliest_s = t.back() + ramp_s_;
    }
    if (t.back() > last_end_s) last = i, last_end_s = t.back();
  }
  // The hold follows the axis that ends last.
  knots[last].first.push_back(last_end_s + std::clamp(x.back(), 0.0, horizon_s_));
  knots[last].second.push_back(0.0);
  for (int i : active_) {
    plan.axis[i].basis = Basis::piecewise_linear;
    plan.axis[i].knots = on_sample_grid(knots[i].first, knots[i].second, 1.0 / r_.sample_hz);
  }
  return plan;
}

double PulseFamily::unknown_scale(std::size_t) const { return 0.02 * longest_period_s(r_); }

std::vector<double> PulseFamily::pulls(const std::vector<double>& x) const {
  return {kHoldPull * std::max(0.0, x.back()) / longest_period_s(r_)};
}

}  // namespace swingfree::detail
