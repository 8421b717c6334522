#include "swingfree/sim/payload.hpp"

#include <cmath>

#include "swingfree/sim/units.hpp"

namespace swingfree {

namespace {
struct Vec3 {
  double x, y, z;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
// omega x v for omega = (0, 0, w).
inline Vec3 cross_z(double w, Vec3 v) { return {-w * v.y, w * v.x, 0.0}; }

struct SinCos {
  double sin, cos;
};

// sin and cos of |x| <= pi/4 together by their Taylor series to x^17 and x^16 (the remainder
// is below 1e-17), within an ulp or so of the library's. glibc's sincos was a third of a
// min_time search's time; this takes two thirds of that.
inline SinCos small_sin_cos(double x) {
  const double z = x * x;
  const double s =
      1.0 + z * (-1.0 / 6.0 + z * (1.0 / 120.0 + z * (-1.0 / 5040.0 + z * (1.0 / 362880.0 +
      z * (-1.0 / 39916800.0 + z * (1.0 / 6227020800.0 + z * (-1.0 / 1307674368000.0 +
      z * (1.0 / 355687428096000.0))))))));
  const double c =
      1.0 + z * (-0.5 + z * (1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40320.0 +
      z * (-1.0 / 3628800.0 + z * (1.0 / 479001600.0 + z * (-1.0 / 87178291200.0 +
      z * (1.0 / 20922789888000.0))))))));
  return {x * s, c};
}

// Swing angles stay well inside pi/4; the luff, up to pi/2, is reflected about pi/4 (pi/2 in
// two parts, so that pi/2 - x keeps its digits). Other angles take the library's.
inline SinCos sin_cos(double x) {
  constexpr double kQuarterPi = 0.78539816339744831;
  constexpr double kHalfPiHigh = 1.5707963267948966, kHalfPiLow = 6.123233995736766e-17;
  if (std::abs(x) <= kQuarterPi) return small_sin_cos(x);
  if (x > kQuarterPi && x <= 2.0 * kQuarterPi) {
    const SinCos r = small_sin_cos((kHalfPiHigh - x) + kHalfPiLow);
    return {r.cos, r.sin};
  }
  return {std::sin(x), std::cos(x)};
}
}  // namespace

SwingAcceleration swing_acceleration(const CraneGeometry& geometry, const Effects& effects,
                                     const JointKinematics& q, const SwingState& s) {
  const auto [s1, c1] = sin_cos(s.tangential_rad);
  const auto [s2, c2] = sin_cos(s.radial_rad);
  const auto [sb, cb] = sin_cos(q.luff_rad);
  const double w_slew = q.slew_rate, dw_slew = q.slew_acc;
  const double L = q.cable_m, dL = q.cable_rate;
  const double d1 = s.tangential_rate, d2 = s.radial_rate;

  // Cable direction w and its tangent basis j1 = dw/d(tangential), j2 = dw/d(radial), all in the
  // slewing frame (e_r, e_t, e_z).
  const Vec3 w{s2 * c1, s1, -c2 * c1};
  const Vec3 j1{-s2 * s1, c1, c2 * s1};
  const Vec3 j2{c2 * c1, 0.0, s2 * c1};
  const Vec3 w12{-c2 * s1, 0.0, -s2 * s1};  // d2w / d(tangential) d(radial)
  const Vec3 w22{-s2 * c1, 0.0, c2 * c1};   // d2w / d(radial)^2 (and d2w/d(tangential)^2 = -w)

  // Rates of w: relative to the slewing frame (w_rel) and to the world (w_dot).
  const Vec3 w_rel = d1 * j1 + d2 * j2;
  const Vec3 w_dot = w_rel + cross_z(w_slew, w);
  // World-frame acceleration of w, less its j*q_ddot part.
  const Vec3 w_acc_rest = (-d1 * d1) * w + (2.0 * d1 * d2) * w12 + (d2 * d2) * w22 +
                          2.0 * cross_z(w_slew, w_rel) + cross_z(dw_slew, w) +
                          cross_z(w_slew, cross_z(w_slew, w));

  // Boom-tip acceleration in the world frame, slewing-frame components.
  const double lb = geometry.boom_length_m;
  const double px = geometry.pivot_offset_m + lb * cb;
  const double dpx = -lb * sb * q.luff_rate;
  const double ddpx = -lb * (cb * q.luff_rate * q.luff_rate + sb * q.luff_acc);
  const double ddpz = lb * (-sb * q.luff_rate * q.luff_rate + cb * q.luff_acc);
  const Vec3 a_tip{ddpx - w_slew * w_slew * px, 2.0 * w_slew * dpx + dw_slew * px, ddpz};

  // Applied accelerations other than the cable tension: gravity, wind, swing damping.
  Vec3 applied{0.0, 0.0, -geometry.gravity_mps2};
  if (effects.wind_x_mps2 != 0.0 || effects.wind_y_mps2 != 0.0) {
    const double cs = std::cos(q.slew_rad), ss = std::sin(q.slew_rad);
    applied.x = cs * effects.wind_x_mps2 + ss * effects.wind_y_mps2;
    applied.y = -ss * effects.wind_x_mps2 + cs * effects.wind_y_mps2;
  }
  if (effects.swing_damping_per_s != 0.0) {
    applied = applied + (-effects.swing_damping_per_s * L) * w_dot;
  }
  if (effects.aero_drag_per_m != 0.0) {
    // Payload velocity in still air: tip velocity plus the cable's own motion.
    const Vec3 v_tip{dpx, w_slew * px, lb * cb * q.luff_rate};
    const Vec3 v = v_tip + dL * w + L * w_dot;
    applied = applied + (-effects.aero_drag_per_m * std::sqrt(dot(v, v))) * v;
  }

  // L * M * q_ddot = J^T * rhs with M = diag(1, cos^2(tangential)); w's own direction is
  // carried by the tension and drops out of the projection.
  const Vec3 rhs = applied + (-1.0) * a_tip + (-2.0 * dL) * w_dot + (-L) * w_acc_rest;
  return SwingAcceleration{dot(j1, rhs) / L, dot(j2, rhs) / (L * c1 * c1)};
}

SwingState rest_swing(const CraneGeometry& geometry, const Effects& effects, double slew_rad) {
  const double cs = std::cos(slew_rad), ss = std::sin(slew_rad);
  const double ux = cs * effects.wind_x_mps2 + ss * effects.wind_y_mps2;
  const double uy = -ss * effects.wind_x_mps2 + cs * effects.wind_y_mps2;
  const double uz = -geometry.gravity_mps2;
  const double norm = std::sqrt(ux * ux + uy * uy + uz * uz);
  SwingState s;
  s.tangential_rad = std::asin(uy / norm);
  s.radial_rad = std::atan2(ux, -uz);
  return s;
}

double pendulum_energy_per_kg(const CraneGeometry& geometry, double cable_m, const SwingState& s) {
  const double c1 = std::cos(s.tangential_rad);
  const double kinetic = 0.5 * cable_m * cable_m *
                         (s.tangential_rate * s.tangential_rate +
                          c1 * c1 * s.radial_rate * s.radial_rate);
  const double potential = -geometry.gravity_mps2 * cable_m * c1 * std::cos(s.radial_rad);
  return kinetic + potential;
}

double pendulum_period_s(const CraneGeometry& geometry, double cable_m) {
  return 2.0 * kPi * std::sqrt(cable_m / geometry.gravity_mps2);
}

}  // namespace swingfree
