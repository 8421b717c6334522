#include "swingfree/diagnose/diagnosis_stages.hpp"

#include <algorithm>
#include <cmath>

namespace swingfree {

namespace {

constexpr int kSwingChannels = 2;
// Longest sensor delay the localization looks for, s.
constexpr double kMaxSensorDelay_s = 1.0;
// A sensor explains the payload-stage error only when offset and delay remove at least this
// share of it, or leave no more than kSensorNoiseFactor times the swing noise: a real sensor
// effect is a pure shift, and a partial fit is a payload effect that a shift happens to mimic
// (wind deflects the rest direction, a wrong cable length shifts the phase).
constexpr double kMinSensorExplained = 0.98;
constexpr double kSensorNoiseFactor = 3.0;

// Time after which an axis' command stays zero: the knot where its last non-zero piece ends.
double active_end_s(const RateProfile& p) {
  const auto& t = p.knot_times_s();
  const auto& r = p.knot_rates();
  for (std::size_t i = r.size(); i-- > 0;) {
    if (r[i] != 0.0) return i + 1 < t.size() ? t[i + 1] : t[i];
  }
  return 0.0;
}

// Per-run intermediate signals of the analysis.
struct RunParts {
  std::array<std::vector<double>, kSwingChannels> replay_measured;  // swing on measured joints
  std::array<std::vector<double>, kSwingChannels> measured;
  std::array<std::vector<Phase>, kAxisCount> axis_phase;
  std::vector<Phase> swing_phase;
};

// Per run and swing channel, the payload-stage error left after the sensor's fit.
using SwingResidual = std::vector<std::array<std::vector<double>, kSwingChannels>>;

std::size_t cell_index(Stage s, int channel, Phase p) {
  // actuator: channels 0..2; payload and sensor: swing channels 0..1.
  const std::size_t base = s == Stage::actuator ? 0
                           : s == Stage::payload ? kAxisCount * kPhaseCount
                                                 : (kAxisCount + kSwingChannels) * kPhaseCount;
  return base + static_cast<std::size_t>(channel) * kPhaseCount + static_cast<std::size_t>(p);
}

// The sensor's share: one delay and per-channel offsets over every run, fitted by least squares
// (offsets in closed form, the delay on the sample grid). Returns the residual after the fit.
SwingResidual sensor_residual(const std::vector<RunParts>& parts,
                              const std::vector<MeasuredRun>& runs) {
  const double hz = runs.front().sample_hz;
  const int max_shift = static_cast<int>(std::floor(kMaxSensorDelay_s * hz));
  int best_shift = 0;
  std::array<double, kSwingChannels> best_offset{};
  double best_sse = HUGE_VAL;
  for (int shift = 0; shift <= max_shift; ++shift) {
    std::array<double, kSwingChannels> sum{}, sum2{};
    std::size_t n = 0;
    for (std::size_t r = 0; r < parts.size(); ++r) {
      // Runs at another rate shift by the same time, rounded to their grid.
      const int sh = static_cast<int>(std::lround(shift * runs[r].sample_hz / hz));
      const std::size_t len = parts[r].measured[0].size();
      for (std::size_t k = 0; k < len; ++k) {
        const std::size_t src = k >= static_cast<std::size_t>(sh) ? k - sh : 0;
        for (int c = 0; c < kSwingChannels; ++c) {
          const double d = parts[r].measured[c][k] - parts[r].replay_measured[c][src];
          sum[c] += d;
          sum2[c] += d * d;
        }
      }
      n += len;
    }
    double sse = 0.0;
    std::array<double, kSwingChannels> offset{};
    for (int c = 0; c < kSwingChannels; ++c) {
      offset[c] = sum[c] / n;
      sse += sum2[c] - sum[c] * offset[c];
    }
    if (sse < best_sse) {
      best_sse = sse;
      best_shift = shift;
      best_offset = offset;
    }
  }
  SwingResidual out(parts.size());
  for (std::size_t r = 0; r < parts.size(); ++r) {
    const int sh = static_cast<int>(std::lround(best_shift * runs[r].sample_hz / hz));
    for (int c = 0; c < kSwingChannels; ++c) {
      const auto& m = parts[r].measured[c];
      const auto& p = parts[r].replay_measured[c];
      out[r][c].resize(m.size());
      for (std::size_t k = 0; k < m.size(); ++k) {
        const std::size_t src = k >= static_cast<std::size_t>(sh) ? k - sh : 0;
        out[r][c][k] = p[src] + best_offset[c] - m[k];
      }
    }
  }
  return out;
}

double rms(double sum_sq, std::size_t n) { return n == 0 ? 0.0 : std::sqrt(sum_sq / n); }

}  // namespace

const char* stage_name(Stage s) {
  switch (s) {
    case Stage::actuator: return "actuator";
    case Stage::payload: return "payload";
    case Stage::sensor: return "sensor";
  }
  return "?";
}

const char* channel_name(Channel c) {
  switch (c) {
    case Channel::slew: return "slew";
    case Channel::luff: return "luff";
    case Channel::hoist: return "hoist";
    case Channel::swing_tangential: return "swing_tangential";
    case Channel::swing_radial: return "swing_radial";
  }
  return "?";
}

const char* phase_name(Phase p) {
  switch (p) {
    case Phase::accelerate: return "accelerate";
    case Phase::coast: return "coast";
    case Phase::decelerate: return "decelerate";
    case Phase::residual: return "residual";
  }
  return "?";
}

Channel axis_channel(Axis a) { return static_cast<Channel>(static_cast<int>(a)); }

double commands_end_s(const JointCommands& c) {
  double end = 0.0;
  for (const RateProfile& p : c.axis) end = std::max(end, active_end_s(p));
  return end;
}

std::vector<Phase> command_phases(const RateProfile& profile, double end_s, double sample_hz,
                                  std::size_t n) {
  double peak = 0.0;
  for (double r : profile.knot_rates()) peak = std::max(peak, std::abs(r));
  // Slopes below this (per s) are a held rate: rounding in a logged command, not a ramp.
  const double tol = 1e-3 * peak;
  std::vector<Phase> out(n, Phase::residual);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / sample_hz;
    if (t >= end_s || peak == 0.0) continue;
    const RateSegment seg = profile.segment_at(t);
    const double rate = seg.rate(t);
    const double growth = rate > 0.0 ? seg.slope : rate < 0.0 ? -seg.slope : std::abs(seg.slope);
    out[k] = growth > tol ? Phase::accelerate : growth < -tol ? Phase::decelerate : Phase::coast;
  }
  return out;
}

Axis primary_axis(const JointCommands& commands) {
  Axis best = Axis::slew;
  double best_end = 0.0;
  for (int a = 0; a < kAxisCount; ++a) {
    const double end = active_end_s(commands.axis[a]);
    if (end > best_end) {
      best_end = end;
      best = static_cast<Axis>(a);
    }
  }
  return best;
}

const GapCell& StageAnalysis::where() const {
  return *std::max_element(cells.begin(), cells.end(), [](const GapCell& a, const GapCell& b) {
    return a.share < b.share;
  });
}

double StageAnalysis::stage_share(Stage s) const {
  double sum = 0.0;
  for (const GapCell& c : cells) {
    if (c.stage == s) sum += c.share;
  }
  return sum;
}

namespace {

// The cells of StageAnalysis, every energy zero, in cell_index order: actuator x the three joint
// channels, then payload and sensor x the two swing channels, each x the four phases.
std::vector<GapCell> empty_cells() {
  std::vector<GapCell> cells;
  for (Stage s : {Stage::actuator, Stage::payload, Stage::sensor}) {
    const int channels = s == Stage::actuator ? kAxisCount : kSwingChannels;
    for (int c = 0; c < channels; ++c) {
      for (int p = 0; p < kPhaseCount; ++p) {
        GapCell cell;
        cell.stage = s;
        cell.channel = s == Stage::actuator ? static_cast<Channel>(c)
                                            : static_cast<Channel>(kAxisCount + c);
        cell.phase = static_cast<Phase>(p);
        cells.push_back(cell);
      }
    }
  }
  return cells;
}

// What the model predicts for one run: the full chain driven by its commands, and the payload
// replayed on the measured (smoothed) joints and on the simulated joints.
struct RunPrediction {
  MeasuredMotion measured;
  RunSignals sim;
  RunSignals on_measured;
  RunSignals on_simulated;
  bool completed() const {
    return sim.completed && on_measured.completed && on_simulated.completed;
  }
};

RunPrediction predict_run(const CraneModel& model, const MeasuredRun& run) {
  RunPrediction out;
  out.measured = smoothed_motion(run);
  out.sim = simulate_signals(model, run);
  out.on_measured = replay_signals(model, out.measured.path);
  out.on_simulated = replay_signals(model, signal_path(out.sim, run.sample_hz));
  return out;
}

RunParts run_parts(const MeasuredRun& run, const RunPrediction& prediction) {
  RunParts part;
  part.measured = {run.swing_tangential_rad, run.swing_radial_rad};
  part.replay_measured = {prediction.on_measured.swing_tangential_rad,
                          prediction.on_measured.swing_radial_rad};
  const double swing_end = commands_end_s(run.commands);
  part.swing_phase = command_phases(run.commands.of(primary_axis(run.commands)), swing_end,
                                    run.sample_hz, run.size());
  return part;
}

// Sums of squares behind GapFigures, over every sample of every run.
struct FigureSums {
  std::array<double, kAxisCount> joint_sq{};
  std::array<double, kSwingChannels> payload_sq{}, full_sq{};
  std::size_t samples{0};
};

void add_figure_sums(const MeasuredRun& run, const RunSignals& sim, const RunParts& part,
                     FigureSums& sums) {
  const std::size_t n = run.size();
  for (std::size_t k = 0; k < n; ++k) {
    for (int a = 0; a < kAxisCount; ++a) {
      const double d = sim.joint[a][k] - run.joint[a][k];
      sums.joint_sq[a] += d * d;
    }
    const double full[2] = {sim.swing_tangential_rad[k] - run.swing_tangential_rad[k],
                            sim.swing_radial_rad[k] - run.swing_radial_rad[k]};
    for (int c = 0; c < kSwingChannels; ++c) {
      const double p = part.replay_measured[c][k] - part.measured[c][k];
      sums.payload_sq[c] += p * p;
      sums.full_sq[c] += full[c] * full[c];
    }
  }
  sums.samples += n;
}

GapFigures figures_of(const FigureSums& sums) {
  GapFigures figures{};
  for (int a = 0; a < kAxisCount; ++a) figures.joint_rms[a] = rms(sums.joint_sq[a], sums.samples);
  for (int c = 0; c < kSwingChannels; ++c) {
    figures.payload_swing_rms_rad[c] = rms(sums.payload_sq[c], sums.samples);
    figures.full_swing_rms_rad[c] = rms(sums.full_sq[c], sums.samples);
  }
  figures.full_chain_rms_rad = rms(sums.full_sq[0] + sums.full_sq[1], 2 * sums.samples);
  return figures;
}

// Actuator stage, per axis: the swing its joint error causes (the payload replayed on the
// simulated joints with this axis measured), split over the phases by its rate error. Sets the
// run's axis phases. False when a replay diverges.
bool add_actuator_energy(const CraneModel& model, const MeasuredRun& run,
                         const RunPrediction& prediction, RunParts& part,
                         std::vector<GapCell>& cells) {
  const std::size_t n = run.size();
  const double dt = 1.0 / run.sample_hz;
  const RunSignals& sim = prediction.sim;
  const RunSignals& on_simulated = prediction.on_simulated;
  for (int a = 0; a < kAxisCount; ++a) {
    const RateProfile& profile = run.commands.axis[a];
    part.axis_phase[a] = command_phases(profile, active_end_s(profile), run.sample_hz, n);
    JointPath mixed = signal_path(sim, run.sample_hz);
    mixed.position[a] = prediction.measured.path.position[a];
    const RunSignals on_mixed = replay_signals(model, mixed);
    if (!on_mixed.completed) return false;
    double energy = 0.0;
    std::array<double, kPhaseCount> weight{};
    std::array<double, kPhaseCount> samples{};
    for (std::size_t k = 0; k < n; ++k) {
      const double e1 = on_simulated.swing_tangential_rad[k] - on_mixed.swing_tangential_rad[k];
      const double e2 = on_simulated.swing_radial_rad[k] - on_mixed.swing_radial_rad[k];
      energy += (e1 * e1 + e2 * e2) * dt;
      const double w = sim.joint_rate[a][k] - prediction.measured.rate[a][k];
      const int p = static_cast<int>(part.axis_phase[a][k]);
      weight[p] += w * w;
      samples[p] += 1.0;
    }
    double weight_sum = 0.0;
    for (double w : weight) weight_sum += w;
    for (int p = 0; p < kPhaseCount; ++p) {
      const double f = weight_sum > 0.0 ? weight[p] / weight_sum : samples[p] / n;
      cells[cell_index(Stage::actuator, a, static_cast<Phase>(p))].energy_rad2_s += energy * f;
    }
  }
  return true;
}

// Whether the sensor fit explains the payload-stage error (kMinSensorExplained of it, or all
// but kSensorNoiseFactor times the swing noise).
bool sensor_explains(const std::vector<RunParts>& parts, const std::vector<MeasuredRun>& runs,
                     const SwingResidual& residual) {
  double before = 0.0, after = 0.0, noise_sq = 0.0;
  std::size_t terms = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    noise_sq += std::pow(swing_noise_rms_rad(runs[r]), 2) * runs[r].size();
    terms += 2 * runs[r].size();
    for (int c = 0; c < kSwingChannels; ++c) {
      for (std::size_t k = 0; k < runs[r].size(); ++k) {
        const double p = parts[r].replay_measured[c][k] - parts[r].measured[c][k];
        before += p * p;
        after += residual[r][c][k] * residual[r][c][k];
      }
    }
  }
  const double noise_floor = kSensorNoiseFactor * kSensorNoiseFactor * noise_sq * 2.0 / terms;
  return before > 0.0 && before - after > 0.0 &&
         (before - after >= kMinSensorExplained * before || after / terms <= noise_floor);
}

// Payload and sensor stages: the payload-stage error by swing phase, the sensor's share of it
// (what its fit removes) when the sensor explains it, the payload's the rest less the swing noise
// (what a right payload model leaves: the replay is compared with the noisy measured swing).
void add_swing_energy(const std::vector<RunParts>& parts, const std::vector<MeasuredRun>& runs,
                      const SwingResidual& residual, bool sensor, std::vector<GapCell>& cells) {
  std::vector<double> noise_energy(cells.size(), 0.0);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const double dt = 1.0 / runs[r].sample_hz;
    const double noise_sq = std::pow(swing_noise_rms_rad(runs[r]), 2);
    for (int c = 0; c < kSwingChannels; ++c) {
      for (std::size_t k = 0; k < runs[r].size(); ++k) {
        const double p = parts[r].replay_measured[c][k] - parts[r].measured[c][k];
        const double rest = sensor ? residual[r][c][k] : p;
        const Phase phase = parts[r].swing_phase[k];
        cells[cell_index(Stage::payload, c, phase)].energy_rad2_s += rest * rest * dt;
        noise_energy[cell_index(Stage::payload, c, phase)] += noise_sq * dt;
        cells[cell_index(Stage::sensor, c, phase)].energy_rad2_s +=
            std::max(0.0, p * p - rest * rest) * dt;
      }
    }
  }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    cells[i].energy_rad2_s = std::max(0.0, cells[i].energy_rad2_s - noise_energy[i]);
  }
}

void set_shares(std::vector<GapCell>& cells) {
  double total = 0.0;
  for (const GapCell& c : cells) total += c.energy_rad2_s;
  for (GapCell& c : cells) c.share = total > 0.0 ? c.energy_rad2_s / total : 0.0;
}

}  // namespace

StageAnalysis analyze_stages(const CraneModel& model, const std::vector<MeasuredRun>& runs) {
  StageAnalysis out;
  out.cells = empty_cells();
  FigureSums sums;
  std::vector<RunParts> parts(runs.size());
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const RunPrediction prediction = predict_run(model, runs[r]);
    if (!prediction.completed()) {
      out.completed = false;
      return out;
    }
    parts[r] = run_parts(runs[r], prediction);
    add_figure_sums(runs[r], prediction.sim, parts[r], sums);
    if (!add_actuator_energy(model, runs[r], prediction, parts[r], out.cells)) {
      out.completed = false;
      return out;
    }
  }
  const SwingResidual residual = sensor_residual(parts, runs);
  add_swing_energy(parts, runs, residual, sensor_explains(parts, runs, residual), out.cells);
  set_shares(out.cells);
  out.figures = figures_of(sums);
  return out;
}

}  // namespace swingfree
