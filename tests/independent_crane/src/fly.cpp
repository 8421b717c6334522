#include "independent_crane/fly.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "command.hpp"
#include "engine.hpp"

namespace independent_crane {

namespace {

using detail::Engine;
using detail::State;

constexpr double kRadPerDeg = 3.141592653589793 / 180.0;

// The integrated run: the state and its derivative at every step end, read between them by cubic
// Hermite interpolation (the engine's dense output).
class Trajectory {
 public:
  Trajectory(const Engine& engine, double duration_s) {
    const std::size_t steps = static_cast<std::size_t>(std::ceil(duration_s / kStep_s)) + 1;
    State x = engine.rest();
    x_.reserve(steps + 1);
    f_.reserve(steps + 1);
    x_.push_back(x);
    f_.push_back(engine.derivative(0.0, x));
    for (std::size_t i = 0; i < steps; ++i) {
      const double t = i * kStep_s, h = kStep_s;
      // Runge-Kutta 3/8 rule.
      const State& k1 = f_.back();
      const State k2 = engine.derivative(t + h / 3.0, x + h / 3.0 * k1);
      const State k3 = engine.derivative(t + 2.0 * h / 3.0, x + h * (k2 - k1 / 3.0));
      const State k4 = engine.derivative(t + h, x + h * (k1 - k2 + k3));
      x += h / 8.0 * (k1 + 3.0 * (k2 + k3) + k4);
      engine.project(t + h, x);
      if (!x.allFinite()) throw std::runtime_error("independent crane: the integration diverged");
      x_.push_back(x);
      f_.push_back(engine.derivative(t + h, x));
    }
  }

  State at(double t) const {
    t = std::max(0.0, t);
    const std::size_t i = std::min(static_cast<std::size_t>(t / kStep_s), x_.size() - 2);
    const double h = kStep_s, s = (t - i * h) / h;
    const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s);
    const double h01 = s * s * (3 - 2 * s), h11 = s * s * (s - 1);
    return h00 * x_[i] + h10 * h * f_[i] + h01 * x_[i + 1] + h11 * h * f_[i + 1];
  }

 private:
  std::vector<State> x_, f_;
};

double quantize(double v, double quantum) {
  return quantum > 0.0 ? std::round(v / quantum) * quantum : v;
}

// The commands as the log records them: read at the row times, linear between rows.
swingfree::JointCommands logged(const swingfree::JointCommands& commands, std::size_t rows,
                                double sample_hz) {
  swingfree::JointCommands out;
  for (int a = 0; a < detail::kAxes; ++a) {
    std::vector<double> t(rows), r(rows);
    for (std::size_t k = 0; k < rows; ++k) {
      t[k] = k / sample_hz;
      r[k] = detail::command_at(commands.axis[a], t[k]).rate;
    }
    out.axis[a] = swingfree::RateProfile(t, r);
  }
  return out;
}

}  // namespace

swingfree::MeasuredRun fly(const Crane& crane, const swingfree::JointCommands& commands,
                           const swingfree::StartConfiguration& start, double duration_s,
                           const SensorModel& sensor, const std::string& name) {
  const Engine engine(crane, commands, start);
  double latest = 0.0;
  for (double s : sensor.skew_s) latest = std::max(latest, s);
  const Trajectory trajectory(engine, duration_s + latest + 4.0 * sensor.jitter_s + 0.01);

  std::mt19937 rng(sensor.seed);
  std::normal_distribution<double> unit(0.0, 1.0);
  const std::size_t rows = static_cast<std::size_t>(std::floor(duration_s * sensor.sample_hz + 1e-9)) + 1;
  swingfree::MeasuredRun run;
  run.name = name;
  run.sample_hz = sensor.sample_hz;
  run.commands = logged(commands, rows, sensor.sample_hz);
  const swingfree::Effects& fx = crane.model.effects;
  const double joint_q[3] = {sensor.joint_quantum_deg * kRadPerDeg,
                             sensor.joint_quantum_deg * kRadPerDeg, sensor.cable_quantum_m};
  for (std::size_t k = 0; k < rows; ++k) {
    const double jitter = sensor.jitter_s * std::clamp(unit(rng), -3.0, 3.0);
    const double row_t = k / sensor.sample_hz + jitter;
    auto read = [&](int channel, double delay_s) {
      const double t = std::max(0.0, row_t + sensor.skew_s[channel] - delay_s);
      return engine.observe(t, trajectory.at(t));
    };
    for (int a = 0; a < detail::kAxes; ++a) {
      run.joint[a].push_back(quantize(read(a, 0.0).joint[a], joint_q[a]));
    }
    // The swing sensor: read sensor_delay_s late, offset, noisy.
    const double noise = sensor.swing_noise_deg * kRadPerDeg;
    run.swing_tangential_rad.push_back(read(3, fx.sensor_delay_s).swing_tangential_rad +
                                       fx.sensor_offset_tangential_rad + noise * unit(rng));
    run.swing_radial_rad.push_back(read(4, fx.sensor_delay_s).swing_radial_rad +
                                   fx.sensor_offset_radial_rad + noise * unit(rng));
  }
  run.start = {run.joint[0][0], run.joint[1][0], run.joint[2][0]};
  return run;
}

}  // namespace independent_crane
