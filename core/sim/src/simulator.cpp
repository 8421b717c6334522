#include "swingfree/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "resumable_run.hpp"
#include "rk4.hpp"
#include "sensor_stage.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree {

namespace {

// State layout: per axis kAxisStates values (kCompactAxisStates without drive-chain effects),
// then the swing (tangential, radial and their rates).
enum AxisState {
  kMotorAngle = 0,  // servo: motor angle relative to its start (rad)
  kMotorRate,       // servo: motor rate (rad/s)
  kCommandDone,     // integral of the conditioned command (joint units): the commanded travel
  kLaggedRate,      // lagged conditioned command (only with a lag)
  kJointTravel,     // joint travel after scale and backlash (only with backlash)
  kAxisStates
};
constexpr int kCompactAxisStates = kLaggedRate;

// The states a run carries. compact: no axis has a drive-chain effect (the common case and the
// optimizer's inner loop), so the chain's states are left out and its steps skipped; what remains
// is computed by the same arithmetic in both layouts, so both give the same bits. full: every
// state of every axis.
enum class StateLayout { compact, full };

template <StateLayout kLayout>
struct Layout {
  static constexpr int kPerAxis =
      kLayout == StateLayout::compact ? kCompactAxisStates : kAxisStates;
  static constexpr int kSwingBase = kPerAxis * kAxisCount;
  using State = std::array<double, kSwingBase + 4>;
  using Axes = std::array<double, kSwingBase>;  // the axes' part of State
};

using SwingVector = std::array<double, 4>;

// What one axis needs during a run, resolved once at its start.
struct AxisDrive {
  bool servo{false};
  ServoParams params{};
  AxisEffects effects{};
  double joint_per_motor{1.0};  // joint units per motor rad: 1/N (slew, luff), r/N (hoist)
  double motor_per_joint{1.0};  // its inverse, and the motor's 1 / tau: the run multiplies
  double inverse_tau_per_s{0.0};  // rather than divides in its inner loop
  double start{0.0};            // joint position at t = 0 (rad or m)
  double rest_error_rad{0.0};   // command minus motor angle held at rest
};

struct AxisMotion {
  double position, rate, acc;
};

// The conditioned command (delay is applied by the caller's segment): dead-band, bias, limit.
struct Conditioned {
  double rate, slope;
};
Conditioned condition(const AxisEffects& e, double rate, double slope) {
  Conditioned c{rate, slope};
  if (e.deadband > 0.0) {
    if (std::abs(rate) <= e.deadband) {
      c = {0.0, 0.0};
    } else {
      c.rate = rate > 0.0 ? rate - e.deadband : rate + e.deadband;
    }
  }
  c.rate += e.rate_bias;
  if (c.rate > e.rate_max) c = {e.rate_max, 0.0};
  if (c.rate < e.rate_min) c = {e.rate_min, 0.0};
  return c;
}

// Where a command goes beyond the servo's saturated speed faster than its motor can follow at
// its saturated acceleration (a drain spike: the amplifier saturates and lets go within
// milliseconds), the servos are sub-stepped kSaturatingRefinement times finer, up to
// kSaturationAftermath_s after: at the stable step alone the plans' residual after the spikes
// came out up to 0.6 % of the swing peak off the converged integration. Slower commands (the
// paper's coasts beyond the saturated speed) enter and leave saturation with their kinks apart,
// which cost little; the test is on the command's values and slopes, so a sampled copy of a
// command is integrated as the command is.
constexpr int kSaturatingRefinement = 5;

// The joint behind a backlash of width `gap` driven by `drive` (travel, rate, acceleration), with
// the joint's travel `joint`; fills the joint travel's derivative. The joint is pushed once the
// drive has crossed the gap; contact is taken up over the last kBacklashContactShare of the gap
// (a linear ramp of the transmitted rate), so the joint's rate stays continuous and its
// acceleration finite: the payload then feels the engagement as the real boom's jerk rather than
// a velocity step it could not follow.
constexpr double kBacklashContactShare = 0.1;
AxisMotion through_backlash(double gap, const AxisMotion& drive, double joint, double* joint_rate) {
  const double half = 0.5 * gap, band = kBacklashContactShare * gap;
  // Progress into the contact band on the side the drive pushes towards.
  const double direction = drive.rate >= 0.0 ? 1.0 : -1.0;
  const double u = (direction * (drive.position - joint) - (half - band)) / band;
  if (u <= 0.0) {
    *joint_rate = 0.0;
    return {joint, 0.0, 0.0};
  }
  const double share = std::min(u, 1.0);
  *joint_rate = share * drive.rate;
  // d(share)/dt = direction * (drive rate - joint rate) / band inside the band.
  const double share_rate = u < 1.0 ? direction * (drive.rate - *joint_rate) / band : 0.0;
  return {joint, *joint_rate, share * drive.acc + share_rate * drive.rate};
}

// True where an axis has no drive-chain effect (every field at its default). The transport delay
// does not count: it shifts the command pieces, in either layout.
bool has_no_drive_effects(const AxisEffects& e) {
  const AxisEffects none{};
  return e.deadband == none.deadband && e.rate_bias == none.rate_bias &&
         e.rate_max == none.rate_max && e.rate_min == none.rate_min && e.lag_s == none.lag_s &&
         e.coulomb_friction_V == none.coulomb_friction_V && e.backlash == none.backlash &&
         e.scale == none.scale;
}

class RunDynamics {
 public:
  RunDynamics(const CraneModel& model, const StartConfiguration& start) : model_(model) {
    const bool servo = model.actuators.model == ActuatorModel::servo;
    const double starts[kAxisCount] = {start.slew_rad, start.luff_rad, start.cable_m};
    for (int a = 0; a < kAxisCount; ++a) {
      AxisDrive& d = drive_[a];
      d.servo = servo;
      d.params = model.actuators.servo[a];
      d.effects = model.effects.axis[a];
      const double joint_per_servo_rad =
          a == static_cast<int>(Axis::hoist) ? model.geometry.drum_radius_m : 1.0;
      d.joint_per_motor = joint_per_servo_rad / d.params.gear_ratio;
      d.motor_per_joint = d.params.gear_ratio / joint_per_servo_rad;
      d.inverse_tau_per_s = 1.0 / d.params.tau_s;
      d.start = starts[a];
      if (servo) servo_rest_position_error(d.params, &d.rest_error_rad);
      no_drive_effects_ = no_drive_effects_ && has_no_drive_effects(d.effects);
    }
  }

  // True where no axis has a drive-chain effect (the compact layout then holds the run).
  bool no_drive_effects() const { return no_drive_effects_; }

  // Joint motion of axis a at time t on the (delayed) command piece seg, from the axis' states s;
  // fills their derivatives in dx.
  template <StateLayout kLayout>
  AxisMotion axis_motion(int a, double t, const RateSegment& seg, const double* s,
                         double* dx) const {
    const AxisDrive& d = drive_[a];
    const AxisEffects& e = d.effects;

    // Conditioned command, optionally lagged.
    double u = seg.rate(t), du = seg.slope;
    if constexpr (kLayout == StateLayout::full) {
      const Conditioned c = condition(e, u, du);
      u = c.rate;
      du = c.slope;
      if (e.lag_s > 0.0) {
        u = s[kLaggedRate];
        du = (c.rate - u) / e.lag_s;
      }
      dx[kLaggedRate] = e.lag_s > 0.0 ? du : 0.0;
    }
    dx[kCommandDone] = u;

    // Actuator.
    AxisMotion m{s[kCommandDone], u, du};
    if (d.servo) {
      const double motor_angle = s[kMotorAngle], motor_rate = s[kMotorRate];
      const double error = d.rest_error_rad + s[kCommandDone] * d.motor_per_joint - motor_angle;
      double v_m = servo_motor_voltage(d.params, u * d.motor_per_joint, motor_rate, error);
      if (kLayout == StateLayout::full && e.coulomb_friction_V != 0.0) {
        v_m -= e.coulomb_friction_V * std::tanh(motor_rate / e.coulomb_friction_width_rad_s);
      }
      // Eq 8 (servo_motor_acceleration) with 1 / tau precomputed.
      const double motor_acc =
          (d.params.km_rad_per_V_s * v_m - motor_rate) * d.inverse_tau_per_s;
      dx[kMotorAngle] = motor_rate;
      dx[kMotorRate] = motor_acc;
      m = {d.joint_per_motor * motor_angle, d.joint_per_motor * motor_rate,
           d.joint_per_motor * motor_acc};
    } else {
      dx[kMotorAngle] = dx[kMotorRate] = 0.0;
    }

    // Gear-ratio error, then backlash between drive and joint.
    if constexpr (kLayout == StateLayout::full) {
      m = {e.scale * m.position, e.scale * m.rate, e.scale * m.acc};
      dx[kJointTravel] = 0.0;
      if (e.backlash > 0.0) {
        m = through_backlash(e.backlash, m, s[kJointTravel], &dx[kJointTravel]);
      }
    }
    m.position += d.start;
    return m;
  }

  // The axes' states' derivatives, and the joints' motion, at time t: the axes never feel the
  // payload, so they are integrated on their own (Integration::step).
  template <StateLayout kLayout>
  void axis_derivative(double t, const typename Layout<kLayout>::Axes& x, const RateSegment* seg,
                       typename Layout<kLayout>::Axes& dx, JointKinematics& q) const {
    constexpr int kPerAxis = Layout<kLayout>::kPerAxis;
    AxisMotion m[kAxisCount];
    for (int a = 0; a < kAxisCount; ++a) {
      m[a] = axis_motion<kLayout>(a, t, seg[a], &x[kPerAxis * a], &dx[kPerAxis * a]);
    }
    const double cable_m = m[2].position + model_.effects.cable_length_offset_m;
    q = {m[0].position, m[0].rate, m[0].acc, m[1].position, m[1].rate,
         m[1].acc,      cable_m,   m[2].rate, m[2].acc};
  }

  // The swing's derivatives (θ1, θ2, θ̇1, θ̇2) under the joints' motion q.
  void swing_derivative(const JointKinematics& q, const SwingVector& x, SwingVector& dx) const {
    const SwingState s{x[0], x[1], x[2], x[3]};
    const SwingAcceleration acc = swing_acceleration(model_.geometry, model_.effects, q, s);
    dx = {s.tangential_rate, s.radial_rate, acc.tangential, acc.radial};
  }

  // Keeps the backlash state inside its gap despite the integrator's discrete steps.
  void constrain(typename Layout<StateLayout::full>::Axes& x) const {
    for (int a = 0; a < kAxisCount; ++a) {
      const AxisEffects& e = drive_[a].effects;
      if (e.backlash <= 0.0) continue;
      double* s = &x[kAxisStates * a];
      const double drive = e.scale * (drive_[a].servo ? drive_[a].joint_per_motor * s[kMotorAngle]
                                                      : s[kCommandDone]);
      const double half = 0.5 * e.backlash;
      s[kJointTravel] = std::clamp(s[kJointTravel], drive - half, drive + half);
    }
  }

  template <StateLayout kLayout>
  Sample sample(double t, const typename Layout<kLayout>::State& x,
                const JointCommands& commands) const {
    constexpr int kPerAxis = Layout<kLayout>::kPerAxis, kSwingBase = Layout<kLayout>::kSwingBase;
    Sample out;
    out.t_s = t;
    double derivative_scratch[kAxisStates];
    for (int a = 0; a < kAxisCount; ++a) {
      const AxisMotion m = axis_motion<kLayout>(a, t, delayed_segment(commands, a, t),
                                                &x[kPerAxis * a], derivative_scratch);
      out.cmd_rate[a] = commands.axis[a].rate_at(t);
      out.joint[a] = m.position;
      out.joint_rate[a] = m.rate;
    }
    out.swing_tangential_rad = x[kSwingBase];
    out.swing_radial_rad = x[kSwingBase + 1];
    return out;
  }

  // The piece of axis a's command that the actuator sees at time t (after the transport delay).
  RateSegment delayed_segment(const JointCommands& commands, int a, double t) const {
    const double delay = drive_[a].effects.transport_delay_s;
    RateSegment seg = commands.axis[a].segment_at(t - delay);
    seg.t0_s += delay;
    return seg;
  }

  double delay(int a) const { return drive_[a].effects.transport_delay_s; }

  // A servo axis' saturated joint speeds (servo_saturated_joint_speed() in this axis' joint
  // units), the negative and the positive direction's, and the acceleration its motor starts
  // with from rest when the amplifier saturates (the smaller speed over the motor's time
  // constant); unbounded without a servo.
  struct Saturation {
    double lowest_rate, highest_rate, acceleration;
  };
  Saturation saturation(int a) const {
    const AxisDrive& d = drive_[a];
    if (!d.servo) return {-HUGE_VAL, HUGE_VAL, HUGE_VAL};
    const double per_motor_speed = d.joint_per_motor * d.params.gear_ratio;
    const double lowest = per_motor_speed * servo_saturated_joint_speed(d.params, false);
    const double highest = per_motor_speed * servo_saturated_joint_speed(d.params, true);
    return {lowest, highest, std::min(-lowest, highest) * d.inverse_tau_per_s};
  }

 private:
  const CraneModel& model_;
  AxisDrive drive_[kAxisCount];
  bool no_drive_effects_{true};
};

template <class State>
bool all_finite(const State& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// Times inside (0, duration) where some axis' delayed command has a knot, sorted, no repeats.
std::vector<double> command_knots(const JointCommands& commands, const RunDynamics& dyn,
                                  double duration_s) {
  std::vector<double> knots;
  for (int a = 0; a < kAxisCount; ++a) {
    for (double t : commands.axis[a].knot_times_s()) {
      const double t_seen = t + dyn.delay(a);
      if (t_seen > 0.0 && t_seen < duration_s) knots.push_back(t_seen);
    }
  }
  std::sort(knots.begin(), knots.end());
  knots.erase(std::unique(knots.begin(), knots.end()), knots.end());
  return knots;
}

// Where a step sub-steps its servos finer (kSaturatingRefinement), as the actuators see the
// command (its delay applied): each piece of a servo axis' command that goes beyond the axis'
// saturated speed, steeper than its saturated acceleration, and kSaturationAftermath_s after it
// (the motor's return to the command). Pieces from `until_s` on are left out, so a command
// known only up to there (a run in chunks) gives the spans the whole one does.
struct SaturatingSpan {
  double from_s, to_s;
};

std::vector<SaturatingSpan> saturating_spans(const JointCommands& commands, const RunDynamics& dyn,
                                             double until_s) {
  std::vector<SaturatingSpan> spans;
  for (int a = 0; a < kAxisCount; ++a) {
    const RunDynamics::Saturation limit = dyn.saturation(a);
    if (!std::isfinite(limit.acceleration)) continue;
    const std::vector<double>& t = commands.axis[a].knot_times_s();
    const std::vector<double>& v = commands.axis[a].knot_rates();
    const double delay = dyn.delay(a);
    for (std::size_t k = 0; k + 1 < t.size() && t[k] + delay < until_s; ++k) {
      const bool beyond = std::max(v[k], v[k + 1]) > limit.highest_rate ||
                          std::min(v[k], v[k + 1]) < limit.lowest_rate;
      if (beyond && std::abs(v[k + 1] - v[k]) > limit.acceleration * (t[k + 1] - t[k])) {
        spans.push_back({t[k] + delay, t[k + 1] + delay + detail::kSaturationAftermath_s});
      }
    }
  }
  return spans;
}

// The integration of one run, resumable: it holds the state at the sample it has reached and
// steps on to a later sample with the commands known by then. simulate() runs it in one go; a
// SimulationStepper in chunks, with the commands growing by each chunk. Both take the same steps
// (every boundary on a sample or a knot), so a run in chunks gives the bits of the one-shot run.
template <StateLayout kLayout>
class Integration final : public detail::ResumableRun {
 public:
  using State = typename Layout<kLayout>::State;
  static constexpr int kSwingBase = Layout<kLayout>::kSwingBase;

  Integration(const CraneModel& model, const StartConfiguration& start, double sample_hz,
              double max_step_s)
      : dyn_(model, start), sample_hz_(sample_hz) {
    // The payload steps at most max_step_s, dividing the sample interval. The servo loops are
    // sub-stepped within their stable step, but not below kMinServoStepShare of the caller's
    // bound: a model that needs less (a motor of microseconds) diverges, as its run then says,
    // rather than taking unbounded time.
    const double sample_dt = 1.0 / sample_hz;
    h_payload_ = sample_dt / std::ceil(sample_dt / max_step_s - 1e-9);
    h_servo_ = std::max(std::min(h_payload_, servo_stable_step_s(model)),
                        kMinServoStepShare * max_step_s);
    const SwingState rest = rest_swing(model.geometry, model.effects, start.slew_rad);
    x_[kSwingBase] = rest.tangential_rad + model.effects.initial_swing_tangential_rad;
    x_[kSwingBase + 1] = rest.radial_rad + model.effects.initial_swing_radial_rad;
    // A run starts at rest: a lagged command starts from the conditioned zero command.
    if constexpr (kLayout == StateLayout::full) {
      for (int a = 0; a < kAxisCount; ++a) {
        const AxisEffects& e = model.effects.axis[a];
        if (e.lag_s > 0.0) x_[kAxisStates * a + kLaggedRate] = condition(e, 0.0, 0.0).rate;
      }
    }
  }

  std::unique_ptr<detail::ResumableRun> clone() const override {
    return std::make_unique<Integration>(*this);
  }

  std::size_t sample_index() const override { return k_; }

  Sample current(const JointCommands& commands) const override {
    return dyn_.template sample<kLayout>(t_, x_, commands);
  }

  // Steps from the current sample to sample k_end, delivering the samples strictly between and,
  // if deliver_end, k_end itself.
  SimulationStatus step_to(const JointCommands& commands, std::size_t k_end, bool deliver_end,
                           SampleSink& sink) override {
    if (diverged_) return SimulationStatus::diverged;
    const double t_end = static_cast<double>(k_end) / sample_hz_;
    // Step boundaries closer than this to a sample or knot are merged with it.
    const double merge_s = 1e-9;
    const std::vector<double> knots = command_knots(commands, dyn_, t_end);
    const std::vector<SaturatingSpan> spans = saturating_spans(commands, dyn_, t_end);
    std::size_t next_knot = 0;
    for (std::size_t k = k_ + 1; k <= k_end;) {
      const double t_sample = static_cast<double>(k) / sample_hz_;
      while (next_knot < knots.size() && knots[next_knot] <= t_ + merge_s) ++next_knot;
      const bool knot_first = next_knot < knots.size() && knots[next_knot] < t_sample - merge_s;
      const double t_stop = knot_first ? knots[next_knot] : t_sample;
      step(commands, t_stop, spans);
      if (!all_finite(x_)) {
        diverged_ = true;
        return SimulationStatus::diverged;
      }
      if (knot_first) {
        ++next_knot;
        continue;
      }
      k_ = k;
      if ((k < k_end || deliver_end) && !sink.on_sample(current(commands))) {
        return SimulationStatus::stopped;
      }
      ++k;
    }
    return SimulationStatus::completed;
  }

 private:
  using Axes = typename Layout<kLayout>::Axes;

  // Within [t_, t_stop] every axis sees one linear piece of its command. The axes never feel the
  // payload: they are integrated first, in sub-steps within the servo's stable step (finer where
  // the step meets a `saturating` span), and the payload then takes classic RK4 steps on the
  // joints' motion at each step's start, midpoint and end (docs/physics.md, "Integration").
  void step(const JointCommands& commands, double t_stop,
            const std::vector<SaturatingSpan>& saturating) {
    const double t_mid = 0.5 * (t_ + t_stop);
    RateSegment seg[kAxisCount];
    for (int a = 0; a < kAxisCount; ++a) seg[a] = dyn_.delayed_segment(commands, a, t_mid);
    const int n_steps =
        std::max(1, static_cast<int>(std::ceil((t_stop - t_) / h_payload_ - 1e-6)));
    const double h = (t_stop - t_) / n_steps;
    // Sub-steps per half step: the midpoint must be a sub-step boundary.
    const bool refined = std::any_of(saturating.begin(), saturating.end(), [&](const auto& s) {
      return s.from_s < t_stop && s.to_s > t_;
    });
    const int n_half = (refined ? kSaturatingRefinement : 1) *
                       std::max(1, static_cast<int>(std::ceil(0.5 * h / h_servo_ - 1e-6)));

    Axes axes, scratch;
    std::copy(x_.begin(), x_.begin() + kSwingBase, axes.begin());
    SwingVector swing;
    std::copy(x_.begin() + kSwingBase, x_.end(), swing.begin());
    JointKinematics q_start, q_mid, q_end;
    dyn_.template axis_derivative<kLayout>(t_, axes, seg, scratch, q_start);
    for (int i = 0; i < n_steps; ++i) {
      const double t0 = t_ + i * h;
      advance_axes(seg, t0, 0.5 * h, n_half, axes, q_mid);
      advance_axes(seg, t0 + 0.5 * h, 0.5 * h, n_half, axes, q_end);
      JointKinematics a_start = q_start, a_mid = q_mid, a_end = q_end;
      match_joint_impulses(h, a_start, a_mid, a_end);
      payload_step(h, a_start, a_mid, a_end, swing);
      q_start = q_end;
    }
    std::copy(axes.begin(), axes.end(), x_.begin());
    std::copy(swing.begin(), swing.end(), x_.begin() + kSwingBase);
    t_ = t_stop;
  }

  // The axes over [t0, t0 + span] in n RK4 sub-steps; q: the joints' motion at the end.
  void advance_axes(const RateSegment* seg, double t0, double span, int n, Axes& axes,
                    JointKinematics& q) const {
    JointKinematics unused;
    const auto derivative = [&](double ts, const Axes& xs, Axes& dxs) {
      dyn_.template axis_derivative<kLayout>(ts, xs, seg, dxs, unused);
    };
    const double hs = span / n;
    for (int j = 0; j < n; ++j) {
      detail::rk4_step(derivative, t0 + j * hs, hs, axes);
      if constexpr (kLayout == StateLayout::full) dyn_.constrain(axes);
    }
    Axes scratch;
    dyn_.template axis_derivative<kLayout>(t0 + span, axes, seg, scratch, q);
  }

  // The servo's fast pole shapes the joints' acceleration within a step; RK4's three samples of
  // it would misplace the kick the payload gets. Each axis' samples are shifted by c0 + c1 τ
  // (τ = 0, 1/2, 1 across the step) so that the payload step's quadratures of the acceleration
  // give the joint's exact rate change and travel (from the sub-stepped axes).
  static void match_joint_impulses(double h, JointKinematics& q0, JointKinematics& qm,
                                   JointKinematics& q1) {
    const auto match = [h](double x0, double v0, double& a0, double& am, double x1, double v1,
                           double& a1) {
      const double rate_gap = (v1 - v0 - h * (a0 + 4.0 * am + a1) / 6.0) / h;
      const double travel_gap = (x1 - x0 - h * v0 - h * h * (a0 / 6.0 + am / 3.0)) / (h * h);
      const double c1 = 6.0 * rate_gap - 12.0 * travel_gap;
      const double c0 = -2.0 * rate_gap + 6.0 * travel_gap;
      a0 += c0;
      am += c0 + 0.5 * c1;
      a1 += c0 + c1;
    };
    match(q0.slew_rad, q0.slew_rate, q0.slew_acc, qm.slew_acc, q1.slew_rad, q1.slew_rate,
          q1.slew_acc);
    match(q0.luff_rad, q0.luff_rate, q0.luff_acc, qm.luff_acc, q1.luff_rad, q1.luff_rate,
          q1.luff_acc);
    match(q0.cable_m, q0.cable_rate, q0.cable_acc, qm.cable_acc, q1.cable_m, q1.cable_rate,
          q1.cable_acc);
  }

  void payload_step(double h, const JointKinematics& q_start, const JointKinematics& q_mid,
                    const JointKinematics& q_end, SwingVector& x) const {
    SwingVector k1, k2, k3, k4, tmp;
    dyn_.swing_derivative(q_start, x, k1);
    for (int i = 0; i < 4; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
    dyn_.swing_derivative(q_mid, tmp, k2);
    for (int i = 0; i < 4; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
    dyn_.swing_derivative(q_mid, tmp, k3);
    for (int i = 0; i < 4; ++i) tmp[i] = x[i] + h * k3[i];
    dyn_.swing_derivative(q_end, tmp, k4);
    for (int i = 0; i < 4; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
  }

  RunDynamics dyn_;
  double sample_hz_;
  double h_payload_{0.0};  // the payload's nominal step
  double h_servo_{0.0};    // the axes' nominal sub-step
  State x_{};
  double t_{0.0};        // time of x_: the sample k_ once a chunk is done
  std::size_t k_{0};     // the sample reached
  bool diverged_{false};
};

template <StateLayout kLayout>
SimulationStatus integrate(const CraneModel& model, const JointCommands& commands,
                           const StartConfiguration& start, const SimulationOptions& options,
                           SampleSink& sink) {
  Integration<kLayout> run(model, start, options.sample_hz, options.max_step_s);
  if (!sink.on_sample(run.current(commands))) return SimulationStatus::stopped;
  return run.step_to(commands, last_sample_index(options), true, sink);
}

SimulationStatus integrate(const CraneModel& model, const JointCommands& commands,
                           const StartConfiguration& start, const SimulationOptions& options,
                           SampleSink& sink) {
  return RunDynamics(model, start).no_drive_effects()
             ? integrate<StateLayout::compact>(model, commands, start, options, sink)
             : integrate<StateLayout::full>(model, commands, start, options, sink);
}

}  // namespace

std::unique_ptr<detail::ResumableRun> detail::make_resumable_run(const CraneModel& model,
                                                                 const StartConfiguration& start,
                                                                 double sample_hz,
                                                                 double max_step_s) {
  if (RunDynamics(model, start).no_drive_effects()) {
    return std::make_unique<Integration<StateLayout::compact>>(model, start, sample_hz, max_step_s);
  }
  return std::make_unique<Integration<StateLayout::full>>(model, start, sample_hz, max_step_s);
}

double servo_stable_step_s(const CraneModel& model) {
  if (model.actuators.model != ActuatorModel::servo) return HUGE_VAL;
  double step = HUGE_VAL;
  for (int a = 0; a < kAxisCount; ++a) {
    const ServoParams& p = model.actuators.servo[a];
    const AxisEffects& e = model.effects.axis[a];
    // The fast pole of tau s^2 + (1 + Km Kp) s + Km KI is about -(1 + Km Kp) / tau; coulomb
    // friction adds its slope at rest, Km F / width. Keep h |pole| below 2.5 (RK4's real-axis
    // limit is 2.78).
    double slope = 1.0 + p.km_rad_per_V_s * p.kp_V_s_per_rad;
    if (e.coulomb_friction_V > 0.0 && e.coulomb_friction_width_rad_s > 0.0) {
      slope += p.km_rad_per_V_s * e.coulomb_friction_V / e.coulomb_friction_width_rad_s;
    }
    const double pole = slope / p.tau_s;
    if (pole > 0.0) step = std::min(step, 2.5 / pole);
  }
  return step;
}

std::size_t last_sample_index(const SimulationOptions& options) {
  return static_cast<std::size_t>(std::floor(options.duration_s * options.sample_hz + 1e-9));
}

SimulationStatus simulate(const CraneModel& model, const JointCommands& commands,
                          const StartConfiguration& start, const SimulationOptions& options,
                          SampleSink& sink) {
  // Callers validate user input (api/); options like these are a programming error.
  if (!(options.sample_hz > 0.0) || !(options.max_step_s > 0.0) || !(options.duration_s >= 0.0)) {
    throw std::invalid_argument("simulate: sample_hz and max_step_s must be > 0, duration_s >= 0");
  }
  if (!detail::has_sensor_effects(model.effects)) return integrate(model, commands, start, options, sink);
  detail::SensorStage sensor(model.effects, options.sample_hz, sink);
  return integrate(model, commands, start, options, sensor);
}

RunLog simulate_run(const CraneModel& model, const JointCommands& commands,
                    const StartConfiguration& start, const SimulationOptions& options) {
  RunLog log;
  log.samples.reserve(static_cast<std::size_t>(options.duration_s * options.sample_hz) + 2);
  SampleCollector sink(log.samples);
  log.status = simulate(model, commands, start, options, sink);
  return log;
}

double default_duration_s(const CraneModel& model, const JointCommands& commands,
                          const StartConfiguration& start) {
  return commands.end_time_s() + 4.0 * pendulum_period_s(model.geometry, start.cable_m);
}

}  // namespace swingfree
