#include "pulse_family.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "swingfree/plan/plan_encoding.hpp"
#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/plan/slew_pulse_train.hpp"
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

}  // namespace

PulseFamily::PulseFamily(const ManeuverRequest& r)
    : r_(r), axes_(axis_setups(r)), ramp_s_(level_ramp_s(r)), horizon_s_(own_time_horizon_s(r)),
      drains_(r) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (axes_[i].active) active_.push_back(i);
  }
  slew_on_fixed_circle_ = axes_[static_cast<int>(Axis::slew)].active &&
                          !axes_[static_cast<int>(Axis::luff)].active &&
                          !axes_[static_cast<int>(Axis::hoist)].active;
}

std::vector<double> PulseFamily::seed(double fraction) const {
  return seed_from(fraction, slew_on_fixed_circle_);
}

std::optional<std::vector<double>> PulseFamily::second_seed(double fraction) const {
  if (!axes_[static_cast<int>(Axis::slew)].active) return std::nullopt;
  return seed_from(fraction, !slew_on_fixed_circle_);
}

std::vector<double> PulseFamily::seed_from(double fraction, bool planar_slew) const {
  if (const auto made = seeds_.find({fraction, planar_slew}); made != seeds_.end()) {
    layouts_[fraction] = made->second.second;
    return made->second.first;
  }
  const AxisSetup& hoist = axes_[static_cast<int>(Axis::hoist)];
  const CableRamp cable{r_.start.cable_m, r_.end.cable_m,
                        hoist.active ? fraction * hoist.speed_limit : 0.0};
  std::vector<double> x;
  std::vector<AxisLayout> layout;
  for (int i : active_) {
    const AxisSetup& s = axes_[i];
    const Axis a = static_cast<Axis>(i);
    const double rate = std::copysign(fraction * s.speed_limit, s.requested);
    // The pulses' runs for a commanded distance; the first ramp starts at t = 0, so every pulse
    // is delayed by half a ramp.
    const auto runs_for = [&](double commanded) {
      const double travel_s = std::abs(commanded) / (fraction * s.speed_limit);
      std::vector<Pulse> runs;
      const std::optional<std::vector<SlewPulse>> train =
          a == Axis::slew && planar_slew
              ? slew_pulse_train(commanded, fraction * s.speed_limit,
                                 0.5 * (r_.start.cable_m + r_.end.cable_m),
                                 r_.model.geometry.gravity_mps2)
              : std::nullopt;
      if (a == Axis::hoist) {
        runs = {{0.0, travel_s}};
      } else if (train) {
        for (const SlewPulse& p : *train) runs.push_back({p.start_s, p.end_s});
      } else {
        runs = runs_of(speed_limited_optimum(travel_s, cable, r_.model.geometry.gravity_mps2));
      }
      for (Pulse& p : runs) p.start_s += ramp_s_, p.end_s += ramp_s_;
      return runs;
    };
    // Drain spikes: the pulses then command the distance the joint ends at.
    const std::optional<DrainSeed> drain = drains_.seed(a, [&](double commanded) {
      std::vector<double> t, v;
      for (const Pulse& p : runs_for(commanded)) append_pulse(p, rate, ramp_s_, &t, &v);
      return RateProfile(t, v);
    });
    const std::vector<Pulse> runs = runs_for(
        drain ? drain->commanded : s.requested + dead_zone_shortfall(r_, a, s.requested));
    for (const Pulse& p : runs) x.insert(x.end(), {p.start_s, p.end_s});
    if (drain) {
      x.insert(x.end(), {drain->first_area / s.speed_limit, drain->end_area / s.speed_limit});
    }
    layout.push_back({static_cast<int>(runs.size()), drain.has_value()});
  }
  x.push_back(0.0);  // hold
  layouts_[fraction] = layout;
  seeds_[{fraction, planar_slew}] = {x, std::move(layout)};
  return x;
}

ManeuverPlan PulseFamily::plan_at(const std::vector<double>& x, double fraction) const {
  return decode(x, fraction, nullptr);
}

double PulseFamily::pinned_duration_s(const std::vector<double>& x, double fraction) const {
  double end_s = 0.0;
  decode(x, fraction, &end_s);
  return end_s;
}

ManeuverPlan PulseFamily::decode(const std::vector<double>& x, double fraction,
                                 double* pulses_end_s) const {
  const std::vector<AxisLayout>& layout = layouts_.at(fraction);
  ManeuverPlan plan;
  for (int i = 0; i < kAxisCount; ++i) {
    plan.axis[i].active = axes_[i].active;
    plan.axis[i].requested_distance = axes_[i].requested;
  }
  std::size_t j = 0;
  int last = active_.front();
  double last_end_s = 0.0, last_pulse_end_s = 0.0;
  std::array<std::pair<std::vector<double>, std::vector<double>>, kAxisCount> knots;
  for (std::size_t k = 0; k < active_.size(); ++k) {
    const int i = active_[k];
    const double rate = std::copysign(fraction * axes_[i].speed_limit, axes_[i].requested);
    auto& [t, v] = knots[i];
    // In order, ramps apart: a solve step that crosses pulses cannot reorder the knots.
    double earliest_s = ramp_s_;
    for (int p = 0; p < layout[k].pulses; ++p, j += 2) {
      Pulse pulse{std::clamp(x[j], earliest_s, std::max(earliest_s, horizon_s_)), 0.0};
      pulse.end_s = std::clamp(x[j + 1], pulse.start_s, std::max(pulse.start_s, horizon_s_));
      append_pulse(pulse, rate, ramp_s_, &t, &v);
      earliest_s = t.back() + ramp_s_;
    }
    last_pulse_end_s = std::max(last_pulse_end_s, t.back());
    if (layout[k].drain) {
      const double speed = axes_[i].speed_limit;
      drains_.add(static_cast<Axis>(i), x[j] * speed, x[j + 1] * speed, &t, &v);
      j += 2;
    }
    if (t.back() > last_end_s) last = i, last_end_s = t.back();
  }
  // The hold follows the axis that ends last.
  const double hold_s = std::clamp(x.back(), 0.0, horizon_s_);
  knots[last].first.push_back(last_end_s + hold_s);
  knots[last].second.push_back(0.0);
  if (pulses_end_s != nullptr) *pulses_end_s = last_pulse_end_s + hold_s;
  for (int i : active_) {
    plan.axis[i].basis = Basis::piecewise_linear;
    plan.axis[i].knots =
        on_sample_grid(RateProfile(knots[i].first, knots[i].second), 1.0 / r_.sample_hz);
  }
  return plan;
}

double PulseFamily::unknown_scale(std::size_t) const { return 0.02 * longest_period_s(r_); }

std::vector<double> PulseFamily::pulls(const std::vector<double>& x) const {
  return {kHoldPull * std::max(0.0, x.back()) / longest_period_s(r_)};
}

}  // namespace swingfree::detail
