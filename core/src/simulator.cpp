#include "swingfree/core/simulator.hpp"

#include <algorithm>
#include <cmath>

#include "swingfree/core/payload.hpp"
#include "swingfree/core/servo.hpp"

namespace swingfree {

namespace {

// State layout: per axis the motor angle (relative to its start) and rate, then the swing.
constexpr int kSwingBase = 2 * kAxisCount;
constexpr int kStateSize = kSwingBase + 4;
using State = std::array<double, kStateSize>;

// What one axis needs during a run, resolved once at its start.
struct AxisDrive {
  bool servo{false};
  ServoParams params{};
  double joint_per_motor{1.0};  // joint units per motor rad: 1/N (slew, luff), r/N (hoist)
  double start{0.0};            // joint position at t = 0 (rad or m)
  double rest_error_rad{0.0};   // command minus motor angle held at rest
};

struct AxisMotion {
  double position, rate, acc;
};

class RunDynamics {
 public:
  RunDynamics(const CraneModel& model, const StartConfiguration& start) : model_(model) {
    const bool servo = model.actuators.model == ActuatorModel::servo;
    const double starts[kAxisCount] = {start.slew_rad, start.luff_rad, start.cable_m};
    for (int a = 0; a < kAxisCount; ++a) {
      AxisDrive& d = drive_[a];
      d.servo = servo;
      d.params = model.actuators.servo[a];
      const double joint_per_servo_rad =
          a == static_cast<int>(Axis::hoist) ? model.geometry.drum_radius_m : 1.0;
      d.joint_per_motor = joint_per_servo_rad / d.params.gear_ratio;
      d.start = starts[a];
      if (servo) servo_rest_position_error(d.params, &d.rest_error_rad);
    }
  }

  // Joint motion of axis a at time t for the command piece seg.
  AxisMotion axis_motion(int a, double t, const RateSegment& seg, const State& x,
                         double* motor_acc) const {
    const AxisDrive& d = drive_[a];
    if (!d.servo) {
      *motor_acc = 0.0;
      return {d.start + seg.integral(t), seg.rate(t), seg.slope};
    }
    const double motor_angle = x[2 * a], motor_rate = x[2 * a + 1];
    const double cmd_motor_rate = seg.rate(t) / d.joint_per_motor;
    const double error = d.rest_error_rad + seg.integral(t) / d.joint_per_motor - motor_angle;
    const double v_m = servo_motor_voltage(d.params, cmd_motor_rate, motor_rate, error);
    *motor_acc = servo_motor_acceleration(d.params, v_m, motor_rate);
    return {d.start + d.joint_per_motor * motor_angle, d.joint_per_motor * motor_rate,
            d.joint_per_motor * *motor_acc};
  }

  void derivative(double t, const State& x, const RateSegment* seg, State& dx) const {
    AxisMotion m[kAxisCount];
    for (int a = 0; a < kAxisCount; ++a) {
      double motor_acc = 0.0;
      m[a] = axis_motion(a, t, seg[a], x, &motor_acc);
      dx[2 * a] = x[2 * a + 1];
      dx[2 * a + 1] = motor_acc;
    }
    const JointKinematics q{m[0].position, m[0].rate, m[0].acc, m[1].position, m[1].rate,
                            m[1].acc,      m[2].position, m[2].rate, m[2].acc};
    const SwingState s{x[kSwingBase], x[kSwingBase + 1], x[kSwingBase + 2], x[kSwingBase + 3]};
    const SwingAcceleration acc = swing_acceleration(model_.geometry, model_.effects, q, s);
    dx[kSwingBase] = s.tangential_rate;
    dx[kSwingBase + 1] = s.radial_rate;
    dx[kSwingBase + 2] = acc.tangential;
    dx[kSwingBase + 3] = acc.radial;
  }

  Sample sample(double t, const State& x, const JointCommands& commands) const {
    Sample out;
    out.t_s = t;
    for (int a = 0; a < kAxisCount; ++a) {
      const RateSegment seg = commands.axis[a].segment_at(t);
      double motor_acc = 0.0;
      const AxisMotion m = axis_motion(a, t, seg, x, &motor_acc);
      out.cmd_rate[a] = seg.rate(t);
      out.joint[a] = m.position;
      out.joint_rate[a] = m.rate;
    }
    out.swing_tangential_rad = x[kSwingBase];
    out.swing_radial_rad = x[kSwingBase + 1];
    return out;
  }

 private:
  const CraneModel& model_;
  AxisDrive drive_[kAxisCount];
};

// One classic fourth-order Runge-Kutta step.
void rk4_step(const RunDynamics& dyn, double t, double h, const RateSegment* seg, State& x) {
  State k1, k2, k3, k4, tmp;
  dyn.derivative(t, x, seg, k1);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  dyn.derivative(t + 0.5 * h, tmp, seg, k2);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  dyn.derivative(t + 0.5 * h, tmp, seg, k3);
  for (int i = 0; i < kStateSize; ++i) tmp[i] = x[i] + h * k3[i];
  dyn.derivative(t + h, tmp, seg, k4);
  for (int i = 0; i < kStateSize; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
}

bool all_finite(const State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// Knot times of all axes inside (0, duration), sorted and without repeats.
std::vector<double> command_knots(const JointCommands& commands, double duration_s) {
  std::vector<double> knots;
  for (const RateProfile& p : commands.axis) {
    for (double t : p.knot_times_s()) {
      if (t > 0.0 && t < duration_s) knots.push_back(t);
    }
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  return knots;
}

}  // namespace

SimulationStatus simulate(const CraneModel& model, const JointCommands& commands,
                          const StartConfiguration& start, const SimulationOptions& options,
                          SampleSink& sink) {
  const RunDynamics dyn(model, start);
  const double sample_dt = 1.0 / options.sample_hz;
  const double h_nominal = sample_dt / std::ceil(sample_dt / options.max_step_s - 1e-9);
  const std::size_t n_samples =
      static_cast<std::size_t>(std::floor(options.duration_s * options.sample_hz + 1e-9)) + 1;
  // Step boundaries closer than this to a sample or knot are merged with it.
  const double merge_s = 1e-9;

  State x{};
  const SwingState rest = rest_swing(model.geometry, model.effects, start.slew_rad);
  x[kSwingBase] = rest.tangential_rad + model.effects.initial_swing_tangential_rad;
  x[kSwingBase + 1] = rest.radial_rad + model.effects.initial_swing_radial_rad;

  if (!sink.on_sample(dyn.sample(0.0, x, commands))) return SimulationStatus::stopped;

  const std::vector<double> knots = command_knots(commands, options.duration_s);
  std::size_t next_knot = 0;
  double t = 0.0;
  for (std::size_t k = 1; k < n_samples;) {
    const double t_sample = static_cast<double>(k) / options.sample_hz;
    while (next_knot < knots.size() && knots[next_knot] <= t + merge_s) ++next_knot;
    const bool knot_first =
        next_knot < knots.size() && knots[next_knot] < t_sample - merge_s;
    const double t_stop = knot_first ? knots[next_knot] : t_sample;

    // Within [t, t_stop] every axis is on one linear piece of its command.
    const double t_mid = 0.5 * (t + t_stop);
    RateSegment seg[kAxisCount];
    for (int a = 0; a < kAxisCount; ++a) seg[a] = commands.axis[a].segment_at(t_mid);
    const int n_steps = std::max(1, static_cast<int>(std::ceil((t_stop - t) / h_nominal - 1e-6)));
    const double h = (t_stop - t) / n_steps;
    for (int i = 0; i < n_steps; ++i) rk4_step(dyn, t + i * h, h, seg, x);
    t = t_stop;
    if (!all_finite(x)) return SimulationStatus::diverged;

    if (knot_first) {
      ++next_knot;
      continue;
    }
    if (!sink.on_sample(dyn.sample(t, x, commands))) return SimulationStatus::stopped;
    ++k;
  }
  return SimulationStatus::completed;
}

namespace {
class CollectingSink final : public SampleSink {
 public:
  explicit CollectingSink(std::vector<Sample>& out) : out_(out) {}
  bool on_sample(const Sample& sample) override {
    out_.push_back(sample);
    return true;
  }

 private:
  std::vector<Sample>& out_;
};
}  // namespace

RunLog simulate_run(const CraneModel& model, const JointCommands& commands,
                    const StartConfiguration& start, const SimulationOptions& options) {
  RunLog log;
  log.samples.reserve(static_cast<std::size_t>(options.duration_s * options.sample_hz) + 2);
  CollectingSink sink(log.samples);
  log.status = simulate(model, commands, start, options, sink);
  return log;
}

double default_duration_s(const CraneModel& model, const JointCommands& commands,
                          const StartConfiguration& start) {
  return commands.end_time_s() + 4.0 * pendulum_period_s(model.geometry, start.cable_m);
}

}  // namespace swingfree
