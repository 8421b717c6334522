// An independent formulation of the payload: a Cartesian point mass in the world frame, held on
// the cable by a constraint force, with the boom tip moved along its own world-frame formula.
// Against it the core's swing-angle model must agree to < 0.01 deg on three-axis maneuvers with
// hoisting, wind, swing damping and a pivot offset.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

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

// The Cartesian reference: payload position r and velocity v in the world frame. The cable
// tension lambda*d (d = r - r_tip) follows from the second derivative of the constraint
// |d|^2 = L(t)^2; after each step r and v are projected back onto the constraint.
class CartesianPayload {
 public:
  CartesianPayload(const CraneModel& model, const Maneuver& m) : model_(model), m_(m) {
    const Effects& e = model.effects;
    const Vector3d rest_dir =
        Vector3d(e.wind_x_mps2, e.wind_y_mps2, -model.geometry.gravity_mps2).normalized();
    r_ = tip(0.0).r + m.start.cable_m * rest_dir;
    v_.setZero();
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
    const Vector3d u = (r_ - tip(t).r).normalized();
    const double slew = bcb_motion(m_.slew, m_.start.slew_rad, t).position;
    const Vector3d e_r(std::cos(slew), std::sin(slew), 0.0), e_t(-std::sin(slew), std::cos(slew), 0.0);
    return {std::asin(u.dot(e_t)), std::atan2(u.dot(e_r), -u.z())};
  }

 private:
  // Joint motion at t on the pieces that hold at piece_t (a step's midpoint).
  TipMotion tip(double t, double piece_t) const {
    return tip_motion(model_.geometry, bcb_motion(m_.slew, m_.start.slew_rad, t, piece_t),
                      bcb_motion(m_.luff, m_.start.luff_rad, t, piece_t));
  }
  TipMotion tip(double t) const { return tip(t, t); }
  Motion1d cable(double t, double piece_t) const {
    return bcb_motion(m_.hoist, m_.start.cable_m, t, piece_t);
  }

  // Payload acceleration: gravity, wind, damping relative to the tip, and the cable tension.
  Vector3d acceleration(double t, double piece_t, const Vector3d& r, const Vector3d& v) const {
    const TipMotion tm = tip(t, piece_t);
    const Motion1d l = cable(t, piece_t);
    const Effects& e = model_.effects;
    const Vector3d d = r - tm.r, d_dot = v - tm.v;
    const Vector3d f = Vector3d(e.wind_x_mps2, e.wind_y_mps2, -model_.geometry.gravity_mps2) -
                       e.swing_damping_per_s * d_dot;
    // (|d|^2)'' / 2 = d.d'' + |d'|^2 = L L'' + L'^2, with d'' = f + lambda d - a_tip.
    const double lambda =
        (l.position * l.acc + l.rate * l.rate - d_dot.squaredNorm() - d.dot(f - tm.a)) /
        d.squaredNorm();
    return f + lambda * d;
  }

  void step(double t, double h) {
    const double mid = t + 0.5 * h;
    const Vector3d k1r = v_, k1v = acceleration(t, mid, r_, v_);
    const Vector3d k2r = v_ + 0.5 * h * k1v;
    const Vector3d k2v = acceleration(mid, mid, r_ + 0.5 * h * k1r, k2r);
    const Vector3d k3r = v_ + 0.5 * h * k2v;
    const Vector3d k3v = acceleration(mid, mid, r_ + 0.5 * h * k2r, k3r);
    const Vector3d k4r = v_ + h * k3v;
    const Vector3d k4v = acceleration(t + h, mid, r_ + h * k3r, k4r);
    r_ += h / 6.0 * (k1r + 2.0 * (k2r + k3r) + k4r);
    v_ += h / 6.0 * (k1v + 2.0 * (k2v + k3v) + k4v);
  }

  // Onto |d| = L and d.d' = L L'.
  void project(double t) {
    const TipMotion tm = tip(t);
    const Motion1d l = cable(t, t);
    const Vector3d u = (r_ - tm.r).normalized();
    r_ = tm.r + l.position * u;
    const Vector3d d_dot = v_ - tm.v;
    v_ = tm.v + l.rate * u + (d_dot - d_dot.dot(u) * u);
  }

  const CraneModel& model_;
  Maneuver m_;
  Vector3d r_, v_;
};

// Largest swing-angle difference (deg) between the core and the Cartesian reference, and the
// largest swing itself, over a run of `duration_s`.
struct Agreement {
  double max_difference_deg{0.0}, max_swing_deg{0.0};
};
Agreement compare_with_reference(const CraneModel& model, const Maneuver& m, double duration_s) {
  const JointCommands commands = test::bcb_commands(m.slew, m.luff, m.hoist);
  SimulationOptions options;
  options.duration_s = duration_s;
  const RunLog log = simulate_run(model, commands, m.start, options);
  EXPECT_EQ(log.status, SimulationStatus::completed);

  CartesianPayload reference(model, m);
  const double dt = 1.0 / options.sample_hz;
  Agreement out;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const Sample& s = log.samples[k];
    if (k > 0) reference.advance(log.samples[k - 1].t_s, dt, 100);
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

TEST(ConstraintReference, ThreeAxisManeuverWithHoistingAgrees) {
  const Agreement a = compare_with_reference(paper_ideal_model(), three_axis_maneuver(), 6.0);
  std::printf("three-axis maneuver: max swing %.3f deg, max difference %.3e deg\n",
              a.max_swing_deg, a.max_difference_deg);
  EXPECT_GT(a.max_swing_deg, 5.0);  // a maneuver that actually swings the payload
  EXPECT_LT(a.max_difference_deg, 0.01);
}

TEST(ConstraintReference, PivotOffsetWindAndDampingAgree) {
  CraneModel model = paper_ideal_model();
  model.geometry.pivot_offset_m = 0.4;
  model.effects.wind_x_mps2 = 0.6;
  model.effects.wind_y_mps2 = -0.4;
  model.effects.swing_damping_per_s = 0.15;
  Maneuver m = three_axis_maneuver();
  m.start.slew_rad = deg_to_rad(-25.0);
  const Agreement a = compare_with_reference(model, m, 6.0);
  std::printf("with offset, wind, damping: max swing %.3f deg, max difference %.3e deg\n",
              a.max_swing_deg, a.max_difference_deg);
  EXPECT_GT(a.max_swing_deg, 5.0);
  EXPECT_LT(a.max_difference_deg, 0.01);
}

}  // namespace
}  // namespace swingfree
