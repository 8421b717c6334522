#include "pulse_family.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "return_leg.hpp"
#include "swingfree/plan/plan_encoding.hpp"
#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/plan/slew_pulse_train.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::detail {

namespace {

// Residual row of the hold h: kHoldPull h / T, T the longest period.
constexpr double kHoldPull = 0.3;
// The largest luff excursion of a slew alone: enough for the tip to follow the chord of a slew
// of about 40 degrees, small enough to leave the tip's height nearly still.
constexpr double kMaxLuffExcursion_rad = 3.0 * kPi / 180.0;

using Pulse = FullSpeedRun;

// The runs shifted later by `by_s`: a pulse's ramps are centred on its edges, so a train whose
// first ramp starts at t = 0 is delayed by half a ramp.
std::vector<Pulse> delayed(std::vector<Pulse> runs, double by_s) {
  for (Pulse& p : runs) p.start_s += by_s, p.end_s += by_s;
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

// Appends p after the knots so far, in order and ramps apart, so that no start or end can reorder
// them: it starts no earlier than *earliest_s and, like its end, no later than latest_s (unless
// *earliest_s already is); *earliest_s then moves a ramp past its last knot.
void append_pulse_in_order(Pulse p, double rate, double ramp_s, double latest_s,
                           double* earliest_s, std::vector<double>* t, std::vector<double>* v) {
  p.start_s = std::clamp(p.start_s, *earliest_s, std::max(*earliest_s, latest_s));
  p.end_s = std::clamp(p.end_s, p.start_s, std::max(p.start_s, latest_s));
  const std::size_t first = t->size();
  append_pulse(p, rate, ramp_s, t, v);
  // A triangle centred on *earliest_s starts on the last knot so far, but for rounding.
  for (std::size_t k = std::max<std::size_t>(first, 1); k < t->size(); ++k) {
    (*t)[k] = std::max((*t)[k], (*t)[k - 1]);
  }
  *earliest_s = t->back() + ramp_s;
}

}  // namespace

PulseFamily::PulseFamily(const ManeuverRequest& r, DrainSplit split)
    : r_(r), axes_(axis_setups(r)), ramp_s_(level_ramp_s(r)), horizon_s_(own_time_horizon_s(r)),
      drains_(r, split) {
  for (int i = 0; i < kAxisCount; ++i) {
    if (axes_[i].active) active_.push_back(i);
    back_speed_limit_[i] = speed_limit(r, static_cast<Axis>(i), -axes_[i].requested);
  }
  luff_still_ = axes_[static_cast<int>(Axis::slew)].active &&
                !axes_[static_cast<int>(Axis::luff)].active;
  in_plane_ = axes_[static_cast<int>(Axis::slew)].active ||
              axes_[static_cast<int>(Axis::luff)].active;
  if (luff_still_) {
    const auto both_ways = [&](auto speed) {
      return std::min(speed(r, Axis::luff, 1.0), speed(r, Axis::luff, -1.0));
    };
    double speed = both_ways(speed_limit);
    if (!std::isfinite(speed)) speed = both_ways(yardstick_speed);
    excursion_luff_ = {true, 0.0, speed, r.position_tolerance_rad};
  }
}

std::vector<double> PulseFamily::seed(double fraction) const {
  if (!in_plane_) return seed_from(fraction, SlewSeed::straight_line);
  std::vector<double> x = seed_from(fraction, SlewSeed::plane);
  return x.empty() ? seed_from(fraction, SlewSeed::straight_line) : x;
}

std::optional<std::vector<double>> PulseFamily::other_seed(double fraction, int k) const {
  if (!in_plane_) return std::nullopt;
  // seed() made the plane's seed first, or found none and seeded the straight line.
  const auto plane = seeds_.find({fraction, SlewSeed::plane});
  const bool found = plane != seeds_.end() && !plane->second.first.empty();
  // A slew whose luff stays solves the planar train first (its swing cannot use the luff's
  // timing), one with the luff the straight line; the order decides between plans of one length.
  // The straight line is left out where it was the seed (no plane's found) and for a slew alone
  // under saturation allowed: that optimum leaves the swing it excites turned with the boom.
  // Under avoid, where a long slew's seeds all end near the creep's tolerance, its near misses
  // (solved again with a longer hold) end some waits sooner (docs/optimizer.md, "min_time over
  // speed-limited pulses").
  std::vector<SlewSeed> others =
      luff_still_ ? std::vector{SlewSeed::planar, SlewSeed::straight_line}
                  : std::vector{SlewSeed::straight_line, SlewSeed::planar};
  if (!found || (luff_still_ && r_.saturation == Saturation::allowed)) {
    std::erase(others, SlewSeed::straight_line);
  }
  if (!axes_[static_cast<int>(Axis::slew)].active) std::erase(others, SlewSeed::planar);
  if (k >= static_cast<int>(others.size())) return std::nullopt;
  return seed_from(fraction, others[k]);
}

const std::vector<PulseFamily::AxisLayout>& PulseFamily::layout_at(double fraction) const {
  return seeds_.at({fraction, seeded_.at(fraction)}).second;
}

std::optional<SlewLuffPulses> PulseFamily::plane_pulses(double slew_rad, double luff_rad,
                                                        double fraction) const {
  const CraneGeometry& g = r_.model.geometry;
  const double luff_start_rad = r_.start.luff_rad;
  const AxisSetup& luff = luff_still_ ? excursion_luff_ : axes_[1];
  // Within a few degrees the tip's height changes by centimetres; never closer to the vertical
  // than half the way there.
  const double most_rad = std::min(kMaxLuffExcursion_rad, 0.5 * (0.5 * kPi - luff_start_rad));
  SlewLuffSetup setup;
  setup.slew_travel_rad = slew_rad;
  setup.slew_speed_rad_s = fraction * axes_[static_cast<int>(Axis::slew)].speed_limit;
  setup.luff_start_rad = luff_start_rad;
  setup.luff_travel_rad = luff_still_ ? 0.0 : luff_rad;
  setup.luff_speed_rad_s = fraction * luff.speed_limit;
  setup.max_excursion_rad = most_rad;
  setup.boom_length_m = g.boom_length_m;
  setup.pivot_offset_m = g.pivot_offset_m;
  setup.cable_m = 0.5 * (r_.start.cable_m + r_.end.cable_m);
  setup.gravity_mps2 = g.gravity_mps2;
  return slew_luff_pulses(setup);
}

const std::array<PulseFamily::AxisSeed, kAxisCount>& PulseFamily::axis_seeds(
    double fraction, bool planar_train) const {
  if (const auto made = axis_seeds_.find({fraction, planar_train}); made != axis_seeds_.end()) {
    return made->second;
  }
  const AxisSetup& hoist = axes_[static_cast<int>(Axis::hoist)];
  const CableRamp cable{r_.start.cable_m, r_.end.cable_m,
                        hoist.active ? coast_fraction(Axis::hoist, fraction) * hoist.speed_limit
                                     : 0.0};
  std::array<AxisSeed, kAxisCount>& seeds = axis_seeds_[{fraction, planar_train}];
  for (int i : active_) {
    const AxisSetup& s = axes_[i];
    const Axis a = static_cast<Axis>(i);
    // Only the slew's seed depends on the planar train.
    if (planar_train && a != Axis::slew) {
      if (const auto straight = axis_seeds_.find({fraction, false});
          straight != axis_seeds_.end()) {
        seeds[i] = straight->second[i];
        continue;
      }
    }
    const double speed = coast_fraction(a, fraction) * s.speed_limit;
    const double rate = std::copysign(speed, s.requested);
    // The pulses' runs for a commanded distance.
    const auto runs_for = [&](double commanded) {
      const double travel_s = std::abs(commanded) / speed;
      std::vector<Pulse> runs;
      const std::optional<std::vector<SlewPulse>> train =
          a == Axis::slew && planar_train
              ? slew_pulse_train(commanded, speed,
                                 0.5 * (r_.start.cable_m + r_.end.cable_m),
                                 r_.model.geometry.gravity_mps2)
              : std::nullopt;
      if (a == Axis::hoist) {
        runs = {{0.0, travel_s}};
      } else if (train) {
        for (const SlewPulse& p : *train) runs.push_back({p.start_s, p.end_s});
      } else {
        runs = full_speed_runs(
            speed_limited_optimum(travel_s, cable, r_.model.geometry.gravity_mps2));
      }
      return delayed(runs, ramp_s_);
    };
    // A return leg against the move: the optimum for its distance at the speed that way, from
    // a ramp after the forward pulses' end.
    const double back_rate = -std::copysign(
        coast_fraction(a, fraction) * back_speed_limit_[i], s.requested);
    // The runs of both legs and how many of them run back.
    const auto legs_runs = [&](double forward, double back) {
      std::vector<Pulse> runs = runs_for(forward);
      const std::vector<Pulse> back_runs =
          delayed(full_speed_runs(speed_limited_optimum(std::abs(back / back_rate), cable,
                                                        r_.model.geometry.gravity_mps2)),
                  runs.back().end_s + ramp_s_);
      runs.insert(runs.end(), back_runs.begin(), back_runs.end());
      return std::pair{runs, back_runs.size()};
    };
    // The rate history of the runs, the last `back_count` of them against the move: in order,
    // as decode() lays them (runs closer than a ramp, narrow ones become triangles two ramps
    // wide, would otherwise leave the knots unsorted).
    const auto command_of = [&](const std::vector<Pulse>& runs, std::size_t back_count) {
      std::vector<double> t, v;
      double earliest_s = ramp_s_;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        append_pulse_in_order(runs[k], k + back_count >= runs.size() ? back_rate : rate, ramp_s_,
                              std::numeric_limits<double>::infinity(), &earliest_s, &t, &v);
      }
      return RateProfile(t, v);
    };
    // Drain spikes: the pulses then command the distance the joint ends at.
    AxisSeed& seed = seeds[i];
    seed.drain =
        drains_.seed(a, [&](double commanded) { return command_of(runs_for(commanded), 0); });
    seed.commanded =
        seed.drain ? seed.drain->commanded : s.requested + dead_zone_shortfall(r_, a, s.requested);
    seed.runs = runs_for(seed.commanded);
    if (seed.drain) continue;
    const std::optional<ReturnLegSeed> legs =
        return_leg_seed(r_, a, [&](double forward, double back) {
          const auto [runs, back_count] = legs_runs(forward, back);
          return command_of(runs, back_count);
        });
    if (legs) {
      seed.commanded = legs->forward;
      std::size_t back_count = 0;
      std::tie(seed.runs, back_count) = legs_runs(legs->forward, legs->back);
      seed.back_pulses = static_cast<int>(back_count);
    }
  }
  return seeds;
}

std::vector<double> PulseFamily::seed_from(double fraction, SlewSeed kind) const {
  if (const auto made = seeds_.find({fraction, kind}); made != seeds_.end()) {
    if (!made->second.first.empty()) seeded_[fraction] = kind;
    return made->second.first;
  }
  std::array<AxisSeed, kAxisCount> seeds = axis_seeds(fraction, kind == SlewSeed::planar);
  constexpr int kSlew = static_cast<int>(Axis::slew), kLuff = static_cast<int>(Axis::luff);
  bool excursion = false;
  if (kind == SlewSeed::plane && (seeds[kSlew].back_pulses > 0 || seeds[kLuff].back_pulses > 0)) {
    seeds_[{fraction, kind}] = {};  // the plane's pulses have no return leg
    return {};
  }
  if (kind == SlewSeed::plane) {
    // The drains' spikes were sized on the straight line's pulses; the solve adapts them.
    const std::optional<SlewLuffPulses> plane =
        plane_pulses(seeds[kSlew].commanded, seeds[kLuff].commanded, fraction);
    if (!plane) {
      seeds_[{fraction, kind}] = {};
      return {};
    }
    const auto runs_of = [&](const std::vector<SlewPulse>& pulses) {
      std::vector<Pulse> runs;
      for (const SlewPulse& p : pulses) runs.push_back({p.start_s, p.end_s});
      return delayed(runs, ramp_s_);
    };
    seeds[kSlew].runs = runs_of(plane->slew);
    seeds[kLuff].runs = runs_of(plane->luff);
    excursion = luff_still_;
  }
  std::vector<double> x;
  std::vector<AxisLayout> layout;
  for (int i = 0; i < kAxisCount; ++i) {
    const AxisSeed& seed = seeds[i];
    if (seed.runs.empty()) continue;
    for (const Pulse& p : seed.runs) x.insert(x.end(), {p.start_s, p.end_s});
    if (seed.drain) {
      const double speed = axes_[i].speed_limit;
      x.insert(x.end(), {seed.drain->first_area / speed, seed.drain->end_area / speed});
    }
    layout.push_back({i, static_cast<int>(seed.runs.size()), seed.drain.has_value(),
                      excursion && i == kLuff, seed.back_pulses});
  }
  x.push_back(0.0);  // hold
  seeded_[fraction] = kind;
  seeds_[{fraction, kind}] = {x, std::move(layout)};
  return x;
}

bool PulseFamily::seeded_drain_spikes() const {
  for (const auto& made : seeds_) {
    for (const AxisLayout& entry : made.second.second) {
      if (entry.drain) return true;
    }
  }
  return false;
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
  const std::vector<AxisLayout>& layout = layout_at(fraction);
  ManeuverPlan plan;
  for (int i = 0; i < kAxisCount; ++i) {
    plan.axis[i].active = axes_[i].active;
    plan.axis[i].requested_distance = axes_[i].requested;
  }
  std::size_t j = 0;
  int last = layout.front().axis;
  double last_end_s = 0.0, last_pulse_end_s = 0.0;
  std::array<std::pair<std::vector<double>, std::vector<double>>, kAxisCount> knots;
  for (const AxisLayout& entry : layout) {
    const int i = entry.axis;
    const AxisSetup& setup = entry.excursion ? excursion_luff_ : axes_[i];
    plan.axis[i].active = true;
    auto& [t, v] = knots[i];
    // In order, ramps apart: a solve step that crosses pulses cannot reorder the knots.
    double earliest_s = ramp_s_;
    for (int p = 0; p < entry.pulses; ++p, j += 2) {
      // An excursion raises the boom (the tip moves in), then lowers it.
      const bool back = p >= entry.pulses - entry.back_pulses;
      const double rate = coast_fraction(static_cast<Axis>(i), fraction) *
                          (back ? -std::copysign(back_speed_limit_[i], setup.requested)
                                : setup.speed_limit * (entry.excursion
                                                           ? (p % 2 == 0 ? 1.0 : -1.0)
                                                           : std::copysign(1.0, setup.requested)));
      append_pulse_in_order({x[j], x[j + 1]}, rate, ramp_s_, horizon_s_, &earliest_s, &t, &v);
    }
    last_pulse_end_s = std::max(last_pulse_end_s, t.back());
    if (entry.drain) {
      const double speed = setup.speed_limit;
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
  for (const AxisLayout& entry : layout) {
    const int i = entry.axis;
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
