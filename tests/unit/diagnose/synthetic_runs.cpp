#include "synthetic_runs.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "independent_crane/fly.hpp"
#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::testing {

namespace {

// A bang-coast-bang move from t0, appended to the knots of one axis.
void append_move(double t0, const BangCoastBang& b, std::vector<double>& t, std::vector<double>& r) {
  const double v = b.peak_rate();
  for (auto [tk, rk] : {std::pair{0.0, 0.0}, {b.tp1_s, v}, {b.tf_s - b.tp2_s, v}, {b.tf_s, 0.0}}) {
    t.push_back(t0 + tk);
    r.push_back(rk);
  }
}

}  // namespace

std::vector<SyntheticManeuver> synthetic_maneuvers(const SyntheticSpec& spec) {
  std::mt19937 rng(spec.seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<SyntheticManeuver> out;
  for (int i = 0; i < spec.runs; ++i) {
    SyntheticManeuver m;
    m.start = {deg_to_rad(uniform(-30.0, 30.0)), deg_to_rad(uniform(35.0, 55.0)), uniform(0.8, 1.3)};
    const bool reversal = i % 2 == 1;
    std::array<RateProfile, kAxisCount> profile;
    double end_s = 0.0;
    for (int a = 0; a < kAxisCount; ++a) {
      if (a == 1 && !spec.move_luff) continue;
      if (a == 2 && !spec.move_hoist) continue;
      const double dist = a == 0 ? deg_to_rad(uniform(25.0, 45.0))
                        : a == 1 ? deg_to_rad(uniform(6.0, 15.0))
                                 : uniform(0.1, 0.2);
      double tf = a == 0 ? uniform(2.8, 4.5) : uniform(2.5, 4.0);
      // Each axis moves either way in half the runs (two in a row each way, the axes staggered):
      // leaving any one run out, the others still show both directions.
      const double direction = (i / 2 + a) % 2 == 0 ? 1.0 : -1.0;
      const double accel_share = uniform(0.15, 0.35), decel_share = uniform(0.15, 0.35);
      // Peak rate dist / (tf (1 - (accel + decel) / 2)): a move below the spec's lowest peak is
      // shortened to reach it.
      const double coast_share = 1.0 - 0.5 * (accel_share + decel_share);
      if (spec.min_peak_rate[a] > 0.0) tf = std::min(tf, dist / (spec.min_peak_rate[a] * coast_share));
      BangCoastBang b{accel_share * tf, decel_share * tf, tf, direction * dist};
      std::vector<double> t, r;
      const double t0 = uniform(0.0, 0.5);
      append_move(t0, b, t, r);
      double axis_end = t0 + tf;
      if (reversal) {
        // Most of the way back after a pause, about as fast: a reversal of the drive that shows
        // the other direction's limits too.
        const double back_distance = -uniform(0.6, 0.9) * b.distance;
        const double tf_back = std::abs(back_distance / b.peak_rate()) / 0.7 * uniform(0.9, 1.1);
        BangCoastBang back{0.3 * tf_back, 0.3 * tf_back, tf_back, back_distance};
        const double t1 = axis_end + uniform(0.5, 1.5);
        append_move(t1, back, t, r);
        axis_end = t1 + tf_back;
      }
      profile[a] = RateProfile(t, r);
      end_s = std::max(end_s, axis_end);
    }
    m.duration_s = end_s + spec.residual_s;
    for (int a = 0; a < kAxisCount; ++a) m.commands.axis[a] = profile[a];
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<MeasuredRun> synthetic_runs(const independent_crane::Crane& truth,
                                        const SyntheticSpec& spec) {
  std::vector<MeasuredRun> out;
  independent_crane::SensorModel sensor = spec.sensor;
  for (const SyntheticManeuver& m : synthetic_maneuvers(spec)) {
    sensor.seed = spec.seed + 7919u + static_cast<std::uint32_t>(out.size());
    out.push_back(independent_crane::fly(truth, m.commands, m.start, m.duration_s, sensor,
                                         "synthetic-" + std::to_string(out.size())));
  }
  return out;
}

std::vector<MeasuredRun> synthetic_runs(const CraneModel& truth, const SyntheticSpec& spec) {
  return synthetic_runs(independent_crane::Crane{truth}, spec);
}

LoggerFloor logger_floor(const std::vector<MeasuredRun>& runs,
                         const independent_crane::SensorModel& sensor) {
  const double noise = deg_to_rad(sensor.swing_noise_deg);
  std::array<double, 2> rate_sq{};
  std::size_t n = 0;
  for (const MeasuredRun& r : runs) {
    const std::vector<double>* swing[2] = {&r.swing_tangential_rad, &r.swing_radial_rad};
    for (int c = 0; c < 2; ++c) {
      for (double v : smooth_local_quadratic(*swing[c], r.sample_hz, 5).rate) rate_sq[c] += v * v;
    }
    n += r.size();
  }
  LoggerFloor out;
  for (int c = 0; c < 2; ++c) {
    const double late_sq = std::pow(sensor.skew_s[3 + c], 2) + std::pow(sensor.jitter_s, 2);
    out.channel_rad[c] = std::sqrt(noise * noise + rate_sq[c] / n * late_sq);
  }
  out.pooled_rad = std::sqrt(0.5 * (std::pow(out.channel_rad[0], 2) + std::pow(out.channel_rad[1], 2)));
  return out;
}

}  // namespace swingfree::testing
