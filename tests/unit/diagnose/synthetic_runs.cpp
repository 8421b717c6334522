#include "synthetic_runs.hpp"

#include <cmath>
#include <random>
#include <string>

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

// The profile sampled at the log rate, as a run log records it.
RateProfile sampled(const RateProfile& p, double sample_hz, double duration_s) {
  std::vector<double> t, r;
  const int n = static_cast<int>(std::floor(duration_s * sample_hz + 1e-9)) + 1;
  for (int k = 0; k < n; ++k) {
    t.push_back(k / sample_hz);
    r.push_back(p.empty() ? 0.0 : p.rate_at(k / sample_hz));
  }
  return RateProfile(t, r);
}

}  // namespace

std::vector<SyntheticManeuver> synthetic_maneuvers(const SyntheticSpec& spec) {
  std::mt19937 rng(spec.seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto sign = [&] { return uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0; };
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
      const double tf = a == 0 ? uniform(2.8, 4.5) : uniform(2.5, 4.0);
      BangCoastBang b{uniform(0.15, 0.35) * tf, uniform(0.15, 0.35) * tf, tf, sign() * dist};
      std::vector<double> t, r;
      const double t0 = uniform(0.0, 0.5);
      append_move(t0, b, t, r);
      double axis_end = t0 + tf;
      if (reversal) {
        // Part of the way back after a pause: a reversal of the drive.
        BangCoastBang back{0.3 * tf, 0.3 * tf, tf, -uniform(0.3, 0.6) * b.distance};
        const double t1 = axis_end + uniform(0.5, 1.5);
        append_move(t1, back, t, r);
        axis_end = t1 + tf;
      }
      profile[a] = RateProfile(t, r);
      end_s = std::max(end_s, axis_end);
    }
    const double duration = end_s + spec.residual_s;
    for (int a = 0; a < kAxisCount; ++a) m.commands.axis[a] = sampled(profile[a], spec.sample_hz, duration);
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<MeasuredRun> synthetic_runs(const CraneModel& truth, const SyntheticSpec& spec) {
  std::mt19937 rng(spec.seed + 7919u);
  std::normal_distribution<double> noise(0.0, deg_to_rad(spec.swing_noise_deg));
  const double q = deg_to_rad(spec.joint_quantum_deg);
  auto quantize = [](double v, double quantum) { return quantum > 0.0 ? std::round(v / quantum) * quantum : v; };
  std::vector<MeasuredRun> out;
  int index = 0;
  for (const SyntheticManeuver& m : synthetic_maneuvers(spec)) {
    SimulationOptions options;
    options.sample_hz = spec.sample_hz;
    options.duration_s = m.commands.end_time_s();
    const RunLog log = simulate_run(truth, m.commands, m.start, options);
    MeasuredRun run;
    run.name = "synthetic-" + std::to_string(index++);
    run.sample_hz = spec.sample_hz;
    run.commands = m.commands;
    for (const Sample& s : log.samples) {
      for (int a = 0; a < kAxisCount; ++a) {
        run.joint[a].push_back(quantize(s.joint[a], a == 2 ? spec.cable_quantum_m : q));
      }
      run.swing_tangential_rad.push_back(s.swing_tangential_rad + noise(rng));
      run.swing_radial_rad.push_back(s.swing_radial_rad + noise(rng));
    }
    run.start = {run.joint[0][0], run.joint[1][0], run.joint[2][0]};
    out.push_back(std::move(run));
  }
  return out;
}

}  // namespace swingfree::testing
