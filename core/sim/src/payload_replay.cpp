#include "swingfree/sim/payload_replay.hpp"

#include <algorithm>
#include <cmath>

#include "rk4.hpp"
#include "sensor_stage.hpp"
#include "swingfree/sim/payload.hpp"

namespace swingfree {

namespace {

struct SplineValue {
  double position, rate, acc;
};

// Natural cubic spline through equally spaced samples y[k] at t = k * dt.
class UniformSpline {
 public:
  UniformSpline(const std::vector<double>& y, double dt) : y_(y), dt_(dt), m_(y.size(), 0.0) {
    // Second derivatives m from m[k-1] + 4 m[k] + m[k+1] = 6 (y[k+1] - 2 y[k] + y[k-1]) / dt^2,
    // with m = 0 at both ends (Thomas algorithm).
    const std::size_t n = y.size();
    if (n < 3) return;
    std::vector<double> c(n, 0.0), d(n, 0.0);
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double rhs = 6.0 * (y[k + 1] - 2.0 * y[k] + y[k - 1]) / (dt * dt);
      const double denom = 4.0 - c[k - 1];
      c[k] = 1.0 / denom;
      d[k] = (rhs - d[k - 1]) / denom;
    }
    for (std::size_t k = n - 2; k >= 1; --k) m_[k] = d[k] - c[k] * m_[k + 1];
  }

  // Position and its first two derivatives at time t (clamped to the sampled span).
  SplineValue at(double t) const {
    const std::size_t n = y_.size();
    const double u = std::clamp(t / dt_, 0.0, static_cast<double>(n - 1));
    const std::size_t k = std::min(static_cast<std::size_t>(u), n - 2);
    const double a = static_cast<double>(k + 1) - u;  // weight of sample k
    const double b = 1.0 - a;                         // weight of sample k + 1
    const double h = dt_;
    return {a * y_[k] + b * y_[k + 1] +
                ((a * a * a - a) * m_[k] + (b * b * b - b) * m_[k + 1]) * h * h / 6.0,
            (y_[k + 1] - y_[k]) / h +
                ((1.0 - 3.0 * a * a) * m_[k] + (3.0 * b * b - 1.0) * m_[k + 1]) * h / 6.0,
            a * m_[k] + b * m_[k + 1]};
  }

 private:
  const std::vector<double>& y_;
  double dt_;
  std::vector<double> m_;
};

using SwingVector = std::array<double, 4>;  // tangential, radial and their rates

SimulationStatus replay(const CraneModel& model, const JointPath& path, SampleSink& sink) {
  const double dt = 1.0 / path.sample_hz;
  const UniformSpline splines[kAxisCount] = {{path.position[0], dt},
                                             {path.position[1], dt},
                                             {path.position[2], dt}};
  const auto joints_at = [&](double t) {
    const SplineValue s = splines[0].at(t), l = splines[1].at(t), h = splines[2].at(t);
    return JointKinematics{s.position, s.rate, s.acc, l.position, l.rate, l.acc,
                           h.position + model.effects.cable_length_offset_m, h.rate, h.acc};
  };
  const auto derivative = [&](double t, const SwingVector& x, SwingVector& dx) {
    const SwingAcceleration acc = swing_acceleration(model.geometry, model.effects, joints_at(t),
                                                     SwingState{x[0], x[1], x[2], x[3]});
    dx = {x[2], x[3], acc.tangential, acc.radial};
  };
  const auto emit = [&](std::size_t k, const SwingVector& x) {
    Sample out;
    out.t_s = static_cast<double>(k) * dt;
    for (int a = 0; a < kAxisCount; ++a) {
      out.joint[a] = path.position[a][k];
      out.joint_rate[a] = splines[a].at(out.t_s).rate;
    }
    out.swing_tangential_rad = x[0];
    out.swing_radial_rad = x[1];
    return sink.on_sample(out);
  };

  const SwingState rest = rest_swing(model.geometry, model.effects, path.position[0][0]);
  SwingVector x{rest.tangential_rad + model.effects.initial_swing_tangential_rad,
                rest.radial_rad + model.effects.initial_swing_radial_rad, 0.0, 0.0};
  if (!emit(0, x)) return SimulationStatus::stopped;
  const int substeps =
      static_cast<int>(std::ceil(dt / SimulationOptions{}.max_step_s - 1e-9));
  const double h = dt / substeps;
  const std::size_t n = path.position[0].size();
  for (std::size_t k = 1; k < n; ++k) {
    const double t0 = static_cast<double>(k - 1) * dt;
    for (int i = 0; i < substeps; ++i) detail::rk4_step(derivative, t0 + i * h, h, x);
    if (!std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); })) {
      return SimulationStatus::diverged;
    }
    if (!emit(k, x)) return SimulationStatus::stopped;
  }
  return SimulationStatus::completed;
}

}  // namespace

SimulationStatus replay_payload(const CraneModel& model, const JointPath& path, SampleSink& sink) {
  if (!detail::has_sensor_effects(model.effects)) return replay(model, path, sink);
  detail::SensorStage sensor(model.effects, path.sample_hz, sink);
  return replay(model, path, sensor);
}

}  // namespace swingfree
