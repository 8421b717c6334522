#include "swingfree/diagnose/diagnosis_run.hpp"

#include <algorithm>
#include <cmath>

#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {

namespace {

// Writes each sample of a run into preallocated signals; stops after the last grid sample.
class SignalSink final : public SampleSink {
 public:
  SignalSink(RunSignals& out, std::size_t n, bool joints) : out_(out), n_(n), joints_(joints) {
    if (joints_) {
      for (int a = 0; a < kAxisCount; ++a) {
        out_.joint[a].resize(n);
        out_.joint_rate[a].resize(n);
      }
    }
    out_.swing_tangential_rad.resize(n);
    out_.swing_radial_rad.resize(n);
  }
  bool on_sample(const Sample& s) override {
    if (k_ >= n_) return false;
    if (joints_) {
      for (int a = 0; a < kAxisCount; ++a) {
        out_.joint[a][k_] = s.joint[a];
        out_.joint_rate[a][k_] = s.joint_rate[a];
      }
    }
    out_.swing_tangential_rad[k_] = s.swing_tangential_rad;
    out_.swing_radial_rad[k_] = s.swing_radial_rad;
    ++k_;
    return k_ < n_;
  }
  std::size_t count() const { return k_; }

 private:
  RunSignals& out_;
  std::size_t n_;
  bool joints_;
  std::size_t k_{0};
};

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Half-width of the joint smoothing window: 0.1 s, at least 2 samples.
int joint_half_width(double sample_hz) {
  return std::max(2, static_cast<int>(std::lround(0.1 * sample_hz)));
}

// Half-width of the noise-estimation window: 0.05 s, at least 2 samples. Short, so the swing
// itself (a ~0.5 Hz pendulum) is almost exactly quadratic over it.
int noise_half_width(double sample_hz) {
  return std::max(2, static_cast<int>(std::lround(0.05 * sample_hz)));
}

}  // namespace

double MeasuredRun::duration_s() const {
  return size() < 2 ? 0.0 : static_cast<double>(size() - 1) / sample_hz;
}

std::vector<RequestIssue> validate_runs(const std::vector<MeasuredRun>& runs) {
  std::vector<RequestIssue> out;
  if (runs.size() < 2) {
    out.push_back({"runs", "held-out scoring needs at least two runs, got " +
                               std::to_string(runs.size())});
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const MeasuredRun& r = runs[i];
    const std::string field = "runs[" + std::to_string(i) + "]";
    const std::string who = "run '" + r.name + "' ";
    if (!(r.sample_hz > 0.0) || !std::isfinite(r.sample_hz)) {
      out.push_back({field, who + "needs a positive sample rate"});
    }
    const std::size_t n = r.size();
    if (n < 3) out.push_back({field, who + "has fewer than 3 samples"});
    bool equal = r.swing_radial_rad.size() == n;
    for (const auto& j : r.joint) equal = equal && j.size() == n;
    if (!equal) {
      out.push_back({field, who + "has signals of unequal length"});
      continue;
    }
    bool finite = all_finite(r.swing_tangential_rad) && all_finite(r.swing_radial_rad);
    for (const auto& j : r.joint) finite = finite && all_finite(j);
    if (!finite) out.push_back({field, who + "has non-finite samples"});
    bool commanded = false;
    for (const RateProfile& p : r.commands.axis) {
      for (double v : p.knot_rates()) commanded = commanded || v != 0.0;
    }
    if (!commanded) {
      out.push_back({field, who + "has no command (every commanded rate is zero): it shows "
                                  "nothing about the actuators"});
    }
  }
  return out;
}

RunSignals simulate_signals(const CraneModel& model, const MeasuredRun& run) {
  RunSignals out;
  SimulationOptions options;
  options.sample_hz = run.sample_hz;
  options.duration_s = run.duration_s();
  options.max_step_s = stable_step_s(model);
  SignalSink sink(out, run.size(), true);
  const SimulationStatus status = simulate(model, run.commands, run.start, options, sink);
  out.completed = status != SimulationStatus::diverged && sink.count() == run.size();
  return out;
}

RunSignals replay_signals(const CraneModel& model, const JointPath& path) {
  RunSignals out;
  const std::size_t n = path.position[0].size();
  SignalSink sink(out, n, false);
  const SimulationStatus status = replay_payload(model, path, sink);
  out.completed = status != SimulationStatus::diverged && sink.count() == n;
  return out;
}

SmoothedSignal smooth_local_quadratic(const std::vector<double>& y, double sample_hz,
                                      int half_width) {
  const int n = static_cast<int>(y.size());
  SmoothedSignal out;
  out.value.assign(y.begin(), y.end());
  out.rate.assign(y.size(), 0.0);
  for (int k = 0; k < n; ++k) {
    // Least squares of y ~ c0 + c1 s + c2 s^2, s = j - k (samples), over the window.
    const int lo = std::max(0, k - half_width), hi = std::min(n - 1, k + half_width);
    if (hi - lo < 2) continue;
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, b0 = 0, b1 = 0, b2 = 0;
    for (int j = lo; j <= hi; ++j) {
      const double s = j - k, s_2 = s * s;
      s0 += 1;
      s1 += s;
      s2 += s_2;
      s3 += s_2 * s;
      s4 += s_2 * s_2;
      b0 += y[j];
      b1 += s * y[j];
      b2 += s_2 * y[j];
    }
    // Cramer's rule on the 3x3 normal equations.
    const double det = s0 * (s2 * s4 - s3 * s3) - s1 * (s1 * s4 - s3 * s2) + s2 * (s1 * s3 - s2 * s2);
    if (det == 0.0) continue;
    const double c0 = (b0 * (s2 * s4 - s3 * s3) - s1 * (b1 * s4 - s3 * b2) + s2 * (b1 * s3 - s2 * b2)) / det;
    const double c1 = (s0 * (b1 * s4 - b2 * s3) - b0 * (s1 * s4 - s3 * s2) + s2 * (s1 * b2 - b1 * s2)) / det;
    out.value[k] = c0;
    out.rate[k] = c1 * sample_hz;
  }
  return out;
}

SmoothedSignal smooth_joint(const std::vector<double>& y, double sample_hz) {
  return smooth_local_quadratic(y, sample_hz, joint_half_width(sample_hz));
}

MeasuredMotion smoothed_motion(const MeasuredRun& run) {
  MeasuredMotion m;
  m.path.sample_hz = run.sample_hz;
  for (int a = 0; a < kAxisCount; ++a) {
    SmoothedSignal s = smooth_joint(run.joint[a], run.sample_hz);
    m.path.position[a] = std::move(s.value);
    m.rate[a] = std::move(s.rate);
  }
  return m;
}

JointPath signal_path(const RunSignals& signals, double sample_hz) {
  JointPath p;
  p.sample_hz = sample_hz;
  p.position = signals.joint;
  return p;
}

namespace {

// Sum of squared residuals of y about its local quadratic fit over noise_half_width, each
// corrected for the fit's own share of the noise at the window's centre, and their number.
struct Scatter {
  double sum{0.0};
  std::size_t count{0};
};

void add_scatter(const std::vector<double>& y, double sample_hz, Scatter& out) {
  const int h = noise_half_width(sample_hz);
  // Share of the noise variance a local quadratic fit over 2h+1 samples keeps at its centre.
  const double hd = h;
  const double centre_weight =
      3.0 * (3.0 * hd * hd + 3.0 * hd - 1.0) / ((2.0 * hd - 1.0) * (2.0 * hd + 1.0) * (2.0 * hd + 3.0));
  const SmoothedSignal s = smooth_local_quadratic(y, sample_hz, h);
  for (std::size_t k = h; k + h < y.size(); ++k) {
    const double r = y[k] - s.value[k];
    out.sum += r * r / (1.0 - centre_weight);
    ++out.count;
  }
}

double scatter_rms(const Scatter& s) { return s.count == 0 ? 0.0 : std::sqrt(s.sum / s.count); }

// The smallest step between two consecutive samples that differ: the encoder's quantum when the
// channel is quantized; 0 for a channel that never changes.
double smallest_step(const std::vector<double>& y) {
  double q = 0.0;
  for (std::size_t k = 1; k < y.size(); ++k) {
    const double d = std::abs(y[k] - y[k - 1]);
    if (d > 0.0 && (q == 0.0 || d < q)) q = d;
  }
  return q;
}

}  // namespace

double swing_noise_rms_rad(const MeasuredRun& run) {
  Scatter s;
  add_scatter(run.swing_tangential_rad, run.sample_hz, s);
  add_scatter(run.swing_radial_rad, run.sample_hz, s);
  return scatter_rms(s);
}

std::array<double, kAxisCount> joint_floor_rms_si(const MeasuredRun& run) {
  std::array<double, kAxisCount> floor{};
  const double half_period_s = 0.5 / run.sample_hz;
  const MeasuredMotion motion = smoothed_motion(run);
  for (int a = 0; a < kAxisCount; ++a) {
    Scatter s;
    add_scatter(run.joint[a], run.sample_hz, s);
    const double q = smallest_step(run.joint[a]);
    double rate_sq = 0.0;
    for (double v : motion.rate[a]) rate_sq += v * v;
    rate_sq /= std::max<std::size_t>(1, motion.rate[a].size());
    floor[a] = std::sqrt(std::pow(scatter_rms(s), 2) + q * q / 12.0 +
                         rate_sq * half_period_s * half_period_s);
  }
  return floor;
}

double stable_step_s(const CraneModel& model) {
  // simulate() sub-steps the servos within servo_stable_step_s, but not below kMinServoStepShare
  // of the payload's step: a faster servo gets a payload step that keeps its sub-step unfloored.
  return std::min(SimulationOptions{}.max_step_s,
                  servo_stable_step_s(model) / kMinServoStepShare);
}

}  // namespace swingfree
