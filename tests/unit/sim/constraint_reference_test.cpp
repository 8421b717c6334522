// An independent formulation of the payload: a Cartesian point mass in the world frame, held on
// the cable by a constraint force, with the boom tip moved along its own world-frame formula and
// the joints either ideal (closed form) or driven by servos integrated here from the seed
// paper's equations, the hoist through its drum. Against it the core's swing-angle model must
// agree to its integration error on three-axis maneuvers with hoisting, wind, swing damping,
// aero drag and a pivot offset.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim_test_support.hpp"

namespace swingfree {
namespace {

using test::bcb_motion;
using test::Motion1d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

// A three-axis maneuver of ideal actuators: bang-coast-bang per axis, known in closed form.
struct Maneuver {
  BangCoastBang slew, luff, hoist;
  StartConfiguration start;
};

// World-frame position, velocity and acceleration of the boom tip:
// r_tip = Rz(slew) (pivot_offset + Lb cos luff, 0, Lb sin luff), differentiated as a product of
// the rotation matrix and the in-plane vector.
struct TipMotion {
  Vector3d r, v, a;
};
TipMotion tip_motion(const CraneGeometry& g, const Motion1d& slew, const Motion1d& luff) {
  const double ca = std::cos(slew.position), sa = std::sin(slew.position);
  Matrix3d rz;
  rz << ca, -sa, 0, sa, ca, 0, 0, 0, 1;
  Matrix3d s;  // d Rz / d slew = Rz * s
  s << 0, -1, 0, 1, 0, 0, 0, 0, 0;
  const Matrix3d rz_dot = slew.rate * rz * s;
  const Matrix3d rz_ddot = slew.acc * rz * s + slew.rate * slew.rate * rz * s * s;
  const double lb = g.boom_length_m, cb = std::cos(luff.position), sb = std::sin(luff.position);
  const Vector3d p(g.pivot_offset_m + lb * cb, 0.0, lb * sb);
  const Vector3d p_dot(-lb * sb * luff.rate, 0.0, lb * cb * luff.rate);
  const Vector3d p_ddot(-lb * (cb * luff.rate * luff.rate + sb * luff.acc), 0.0,
                        lb * (-sb * luff.rate * luff.rate + cb * luff.acc));
  return {rz * p, rz_dot * p + rz * p_dot, rz_ddot * p + 2.0 * rz_dot * p_dot + rz * p_ddot};
}

// The joint servo of each axis (seed eqs 4-10, docs/physics.md "Joint servos"), written out here
// from the equations on the motor side: motor angle = N * joint angle (slew, luff) or
// N * cable length / drum radius (hoist). Only the model's parameter values are shared with the
// core, not its formulation.
struct ReferenceServo {
  ServoParams p;
  double joint_per_motor;  // 1/N, or drum radius / N for the hoist
  double rest_error;       // command minus motor angle at rest: the smallest |e| with
                           // |KI e + Vb| <= Vdz
  ReferenceServo(const ServoParams& params, double joint_per_servo_rad)
      : p(params), joint_per_motor(joint_per_servo_rad / params.gear_ratio) {
    const double excess = std::abs(p.v_bias_V) - p.v_deadzone_V;
    rest_error = excess <= 0.0 ? 0.0 : -std::copysign(excess, p.v_bias_V) / p.ki_V_per_rad;
  }
  // Motor acceleration for the commanded travel (joint units, from the start) and rate.
  double motor_acc(const Motion1d& command, double motor_angle, double motor_rate) const {
    const double cmd_angle = rest_error + command.position / joint_per_motor;
    const double cmd_rate = command.rate / joint_per_motor;
    const double v_i = (p.kp_V_s_per_rad + p.kf_V_s_per_rad) * cmd_rate -
                       p.kp_V_s_per_rad * motor_rate + p.ki_V_per_rad * (cmd_angle - motor_angle);
    const double v_c = std::clamp(v_i, p.v_min_V, p.v_max_V) + p.v_bias_V;
    const double v_m = v_c > p.v_deadzone_V    ? v_c - p.v_deadzone_V
                       : v_c < -p.v_deadzone_V ? v_c + p.v_deadzone_V
                                               : 0.0;
    return (p.km_rad_per_V_s * v_m - motor_rate) / p.tau_s;
  }
};

// The Cartesian reference: payload position r and velocity v in the world frame, and with servos
// each axis' motor angle (from its start) and rate, integrated together. The cable tension
// lambda*d (d = r - r_tip) follows from the second derivative of the constraint |d|^2 = L(t)^2;
// after each step r and v are projected back onto the constraint.
class CartesianPayload {
 public:
  CartesianPayload(const CraneModel& model, const Maneuver& m) : model_(model), m_(m) {
    servo_ = model.actuators.model == ActuatorModel::servo;
    for (int a = 0; a < kAxisCount; ++a) {
      const double joint_per_servo_rad = a == 2 ? model.geometry.drum_radius_m : 1.0;
      servos_.emplace_back(model.actuators.servo[a], joint_per_servo_rad);
    }
    const Effects& e = model.effects;
    const Vector3d rest_dir =
        Vector3d(e.wind_x_mps2, e.wind_y_mps2, -model.geometry.gravity_mps2).normalized();
    x_.setZero();
    const Joints q = joints(0.0, 0.0, x_);
    x_.segment<3>(kR) = tip_motion(model.geometry, q.slew, q.luff).r + q.cable.position * rest_dir;
  }

  // Advance from t to t + h in n RK4 steps.
  void advance(double t, double h, int n) {
    const double dt = h / n;
    for (int i = 0; i < n; ++i) {
      step(t + i * dt, dt);
      project(t + (i + 1) * dt);
    }
  }

  // Swing angles of the cable at time t, as docs/conventions.md defines them.
  std::array<double, 2> swing_rad(double t) const {
    const Joints q = joints(t, t, x_);
    const Vector3d tip = tip_motion(model_.geometry, q.slew, q.luff).r;
    const Vector3d u = (x_.segment<3>(kR) - tip).normalized();
    const double slew = q.slew.position;
    const Vector3d e_r(std::cos(slew), std::sin(slew), 0.0);
    const Vector3d e_t(-std::sin(slew), std::cos(slew), 0.0);
    return {std::asin(u.dot(e_t)), std::atan2(u.dot(e_r), -u.z())};
  }

 private:
  // State: motor angles (3), motor rates (3), then r and v.
  using State = Eigen::Matrix<double, 12, 1>;
  static constexpr int kMotorAngle = 0, kMotorRate = 3, kR = 6, kV = 9;

  struct Joints {
    Motion1d slew, luff, cable;
    std::array<double, kAxisCount> motor_acc{};
  };

  // Joint motion at t on the command pieces that hold at piece_t (a step's midpoint): the
  // commands' closed form for ideal actuators, the servo states' for servos.
  Joints joints(double t, double piece_t, const State& x) const {
    const BangCoastBang* b[kAxisCount] = {&m_.slew, &m_.luff, &m_.hoist};
    const double start[kAxisCount] = {m_.start.slew_rad, m_.start.luff_rad, m_.start.cable_m};
    Motion1d q[kAxisCount];
    Joints out;
    for (int a = 0; a < kAxisCount; ++a) {
      if (!servo_) {
        q[a] = bcb_motion(*b[a], start[a], t, piece_t);
        continue;
      }
      const ReferenceServo& s = servos_[a];
      const double angle = x[kMotorAngle + a], rate = x[kMotorRate + a];
      out.motor_acc[a] = s.motor_acc(bcb_motion(*b[a], 0.0, t, piece_t), angle, rate);
      q[a] = {start[a] + s.joint_per_motor * angle, s.joint_per_motor * rate,
              s.joint_per_motor * out.motor_acc[a]};
    }
    out.slew = q[0];
    out.luff = q[1];
    out.cable = q[2];
    return out;
  }

  // State derivative: the motors', and the payload's under gravity, wind, damping relative to the
  // tip, aero drag -k |v| v in still air, and the cable tension.
  State derivative(double t, double piece_t, const State& x) const {
    const Joints q = joints(t, piece_t, x);
    const TipMotion tm = tip_motion(model_.geometry, q.slew, q.luff);
    const Motion1d& l = q.cable;
    const Effects& e = model_.effects;
    const Vector3d r = x.segment<3>(kR), v = x.segment<3>(kV);
    const Vector3d d = r - tm.r, d_dot = v - tm.v;
    const Vector3d f = Vector3d(e.wind_x_mps2, e.wind_y_mps2, -model_.geometry.gravity_mps2) -
                       e.swing_damping_per_s * d_dot - e.aero_drag_per_m * v.norm() * v;
    // (|d|^2)'' / 2 = d.d'' + |d'|^2 = L L'' + L'^2, with d'' = f + lambda d - a_tip.
    const double lambda =
        (l.position * l.acc + l.rate * l.rate - d_dot.squaredNorm() - d.dot(f - tm.a)) /
        d.squaredNorm();
    State dx;
    dx.segment<3>(kMotorAngle) = x.segment<3>(kMotorRate);
    dx.segment<3>(kMotorRate) = Vector3d(q.motor_acc[0], q.motor_acc[1], q.motor_acc[2]);
    dx.segment<3>(kR) = v;
    dx.segment<3>(kV) = f + lambda * d;
    return dx;
  }

  void step(double t, double h) {
    const double mid = t + 0.5 * h;
    const State k1 = derivative(t, mid, x_);
    const State k2 = derivative(mid, mid, x_ + 0.5 * h * k1);
    const State k3 = derivative(mid, mid, x_ + 0.5 * h * k2);
    const State k4 = derivative(t + h, mid, x_ + h * k3);
    x_ += h / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
  }

  // Onto |d| = L and d.d' = L L'.
  void project(double t) {
    const Joints q = joints(t, t, x_);
    const TipMotion tm = tip_motion(model_.geometry, q.slew, q.luff);
    const Vector3d u = (x_.segment<3>(kR) - tm.r).normalized();
    x_.segment<3>(kR) = tm.r + q.cable.position * u;
    const Vector3d d_dot = x_.segment<3>(kV) - tm.v;
    x_.segment<3>(kV) = tm.v + q.cable.rate * u + (d_dot - d_dot.dot(u) * u);
  }

  const CraneModel& model_;
  Maneuver m_;
  bool servo_{false};
  std::vector<ReferenceServo> servos_;
  State x_;
};

// Largest swing-angle difference (deg) between the core and the Cartesian reference, and the
// largest swing itself, over a run of `duration_s`.
struct Agreement {
  double max_difference_deg{0.0}, max_swing_deg{0.0};
};
Agreement compare_with_reference(const CraneModel& model, const Maneuver& m, double duration_s,
                                  double core_step_s = SimulationOptions{}.max_step_s,
                                  int reference_steps_per_sample = 100) {
  const JointCommands commands = test::bcb_commands(m.slew, m.luff, m.hoist);
  SimulationOptions options;
  options.duration_s = duration_s;
  options.max_step_s = core_step_s;
  const RunLog log = simulate_run(model, commands, m.start, options);
  EXPECT_EQ(log.status, SimulationStatus::completed);

  CartesianPayload reference(model, m);
  const double dt = 1.0 / options.sample_hz;
  Agreement out;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const Sample& s = log.samples[k];
    if (k > 0) reference.advance(log.samples[k - 1].t_s, dt, reference_steps_per_sample);
    const auto ref = reference.swing_rad(s.t_s);
    out.max_difference_deg = std::max(
        {out.max_difference_deg, rad_to_deg(std::abs(s.swing_tangential_rad - ref[0])),
         rad_to_deg(std::abs(s.swing_radial_rad - ref[1]))});
    out.max_swing_deg = std::max({out.max_swing_deg, rad_to_deg(std::abs(s.swing_tangential_rad)),
                                  rad_to_deg(std::abs(s.swing_radial_rad))});
  }
  return out;
}

// Slew 0 -> 60 deg, luff 40 -> 70 deg, cable 1.2 -> 0.9 m; every knot lies on the 100 Hz sample
// grid so that the reference's steps never straddle a jump of the joint accelerations.
Maneuver three_axis_maneuver() {
  return Maneuver{BangCoastBang{1.2, 1.5, 3.5, deg_to_rad(60.0)},
                  BangCoastBang{1.0, 0.8, 3.0, deg_to_rad(30.0)},
                  BangCoastBang{0.7, 0.9, 2.5, -0.3},
                  StartConfiguration{0.0, deg_to_rad(40.0), 1.2}};
}

// The ideal-actuator comparisons run the core at 2.5 ms: their bound is that step's RK4 error.
constexpr double kIdealCoreStep_s = 0.0025;

TEST(ConstraintReference, ThreeAxisManeuverWithHoistingAgrees) {
  const Agreement a =
      compare_with_reference(paper_ideal_model(), three_axis_maneuver(), 6.0, kIdealCoreStep_s);
  std::printf("three-axis maneuver: max swing %.3f deg, max difference %.3e deg\n",
              a.max_swing_deg, a.max_difference_deg);
  EXPECT_GT(a.max_swing_deg, 5.0);  // a maneuver that actually swings the payload
  // Measured 6.1e-9 deg: the core's RK4 error at its 2.5 ms step (the reference steps 0.1 ms),
  // the size of its default-step error on the paper maneuver (convergence_test: 3.4e-9 deg).
  EXPECT_LT(a.max_difference_deg, 2e-8);
}

// A pivot offset of 0.4 m, wind (0.6, -0.4) m/s^2 and swing damping 0.15 1/s on a model.
CraneModel with_offset_wind_and_damping(CraneModel model) {
  model.geometry.pivot_offset_m = 0.4;
  model.effects.wind_x_mps2 = 0.6;
  model.effects.wind_y_mps2 = -0.4;
  model.effects.swing_damping_per_s = 0.15;
  return model;
}

TEST(ConstraintReference, PivotOffsetWindAndDampingAgree) {
  const CraneModel model = with_offset_wind_and_damping(paper_ideal_model());
  Maneuver m = three_axis_maneuver();
  m.start.slew_rad = deg_to_rad(-25.0);
  const Agreement a = compare_with_reference(model, m, 6.0, kIdealCoreStep_s);
  std::printf("with offset, wind, damping: max swing %.3f deg, max difference %.3e deg\n",
              a.max_swing_deg, a.max_difference_deg);
  EXPECT_GT(a.max_swing_deg, 5.0);
  EXPECT_LT(a.max_difference_deg, 2e-8);  // measured 5.3e-9 deg, the core's step error as above
}

TEST(ConstraintReference, ServosHoistDrumAndAeroDragAgree) {
  CraneModel model = with_offset_wind_and_damping(paper_servo_model());
  model.effects.aero_drag_per_m = 0.8;
  // Every axis saturates (slew 27.9 deg/s commanded against 13.5 deg/s, hoist 0.18 against
  // 0.05 m/s), so the run crosses the saturation and dead-zone kinks.
  const Maneuver m = three_axis_maneuver();
  const Agreement coarse = compare_with_reference(model, m, 6.0);
  const Agreement fine = compare_with_reference(model, m, 6.0, 0.0001);
  const Agreement finer = compare_with_reference(model, m, 6.0, 0.000025, 400);
  std::printf("servos, drum, drag: max swing %.3f deg, max difference %.3e deg at the core's "
              "default step, %.3e deg at 0.1 ms, %.3e deg with both at 0.025 ms\n",
              coarse.max_swing_deg, coarse.max_difference_deg, fine.max_difference_deg,
              finer.max_difference_deg);
  EXPECT_GT(coarse.max_swing_deg, 5.0);
  // Measured 7.1e-6 deg at the default step (10 ms, the servos in 2.5 ms sub-steps): the core's
  // local error where a saturation or dead-zone kink falls inside a sub-step (docs/physics.md,
  // "Integration"; convergence_test measures 5.4e-6 deg on the paper's servo maneuver).
  EXPECT_LT(coarse.max_difference_deg, 1.5e-5);
  // The core sub-steps its servos within each payload step and the reference steps both
  // together, so their errors at the kinks differ even at equal steps: the difference is the
  // two discretizations' and must vanish as both refine. Measured 5.7e-9 deg at 0.1 ms and
  // 7.9e-10 deg at 0.025 ms (7.3-fold; at least first order asserted).
  EXPECT_LT(fine.max_difference_deg, 1e-8);
  EXPECT_LT(finer.max_difference_deg, fine.max_difference_deg / 4.0);
}

}  // namespace
}  // namespace swingfree
