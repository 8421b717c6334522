#include "load.hpp"

#include <cmath>

namespace independent_crane::detail {

using Eigen::Map;
using Eigen::Vector3d;

TipKinematics rigid_tip(const swingfree::CraneGeometry& g, const JointMotion& slew,
                        const JointMotion& luff) {
  // In cylindrical coordinates: radius rho = pivot_offset + Lb cos(luff), height Lb sin(luff),
  // azimuth the slew.
  const double lb = g.boom_length_m, cb = std::cos(luff.position), sb = std::sin(luff.position);
  const double rho = g.pivot_offset_m + lb * cb;
  const double rho_v = -lb * sb * luff.rate;
  const double rho_a = -lb * (cb * luff.rate * luff.rate + sb * luff.acc);
  const double ca = std::cos(slew.position), sa = std::sin(slew.position);
  const double w = slew.rate, dw = slew.acc;
  TipKinematics k;
  k.r = Vector3d(rho * ca, rho * sa, lb * sb);
  k.v = Vector3d(rho_v * ca - rho * sa * w, rho_v * sa + rho * ca * w, lb * cb * luff.rate);
  // Radial, centripetal, Coriolis and azimuthal terms.
  const double radial = rho_a - rho * w * w, azimuthal = 2.0 * rho_v * w + rho * dw;
  k.a = Vector3d(radial * ca - azimuthal * sa, radial * sa + azimuthal * ca,
                 lb * (-sb * luff.rate * luff.rate + cb * luff.acc));
  return k;
}

HangingLoad::HangingLoad(const Crane& crane)
    : fx_(crane.model.effects),
      gravity_wind_(fx_.wind_x_mps2, fx_.wind_y_mps2, -crane.model.geometry.gravity_mps2),
      hook_(crane.hook.rigging_length_m > 0.0),
      flexible_(crane.boom_tip.frequency_hz > 0.0),
      rigging_m_(crane.hook.rigging_length_m),
      tip_compliance_(flexible_ ? crane.boom_tip.load_to_tip_mass : 0.0),
      tip_w_(2.0 * 3.141592653589793 * crane.boom_tip.frequency_hz),
      tip_zeta_(crane.boom_tip.damping_ratio) {
  const double ratio = hook_ ? crane.hook.payload_to_hook_mass : 0.0;
  hook_mass_ = 1.0 / (1.0 + ratio);
  payload_mass_ = ratio / (1.0 + ratio);
}

void HangingLoad::rest(const TipKinematics& tip, const JointMotion& cable_motion,
                       double slew_rate, double* x) const {
  Map<Eigen::Matrix<double, kLoadStates, 1>> s(x);
  s.setZero();
  // The tip sags until its spring carries the hanging weight: w^2 delta = (m / m_tip) g_vec.
  if (flexible_) s.segment<3>(kTipD) = tip_compliance_ * gravity_wind_ / (tip_w_ * tip_w_);
  const Vector3d down = gravity_wind_.normalized();
  s.segment<3>(kHookR) = tip.r + s.segment<3>(kTipD) + cable_motion.position * down;
  s.segment<3>(kPayloadR) = s.segment<3>(kHookR) + rigging_m_ * down;
  const Vector3d d1 = cable_motion.position * down;
  s.segment<3>(kHookV) = tip.v + cable_motion.rate * down + slew_rate * Vector3d::UnitZ().cross(d1);
  s.segment<3>(kPayloadV) = s.segment<3>(kHookV);
}

Vector3d HangingLoad::cable(const TipKinematics& tip, const double* x) const {
  return Map<const Vector3d>(x + kHookR) - tip.r - Map<const Vector3d>(x + kTipD);
}

// Per unit mass: gravity and wind, damping of the velocity relative to the point the mass hangs
// from, quadratic drag in still air.
Vector3d HangingLoad::applied(const Vector3d& v, const Vector3d& v_anchor) const {
  return gravity_wind_ - fx_.swing_damping_per_s * (v - v_anchor) - fx_.aero_drag_per_m * v.norm() * v;
}

void HangingLoad::derivative(const TipKinematics& tip, const JointMotion& cable_motion,
                             const double* x, double* dx) const {
  const Vector3d r1(x + kHookR), v1(x + kHookV), r2(x + kPayloadR), v2(x + kPayloadV);
  const Vector3d delta(x + kTipD), delta_v(x + kTipDV);
  const Vector3d p = tip.r + delta, p_v = tip.v + delta_v;
  // Tip acceleration without the cable's pull: the rigid tip's, or, for the tip mass on its
  // spring, the spring's alone (the boom moves the spring's base, so the deflection feels the
  // boom's acceleration as the pendulum does: delta'' = p0 + pull - tip.a below).
  const Vector3d p0 = flexible_
                          ? Vector3d(-tip_w_ * tip_w_ * delta - 2.0 * tip_zeta_ * tip_w_ * delta_v)
                          : tip.a;
  const Vector3d d1 = r1 - p, d1_v = v1 - p_v, d2 = r2 - r1, d2_v = v2 - v1;
  const Vector3d f1 = applied(v1, p_v), f2 = applied(v2, v1);
  const double m1 = hook_mass_, m2 = payload_mass_, kappa = tip_compliance_;
  const double L = cable_motion.position, dL = cable_motion.rate, ddL = cable_motion.acc;

  // Tensions tau (force -tau d on the lower mass, +tau d on the upper): (|d|^2)'' = 2 (L L'' + L'^2)
  // for the cable, 0 for the rigging.
  double tau1 = 0.0, tau2 = 0.0;
  const double b1 = L * ddL + dL * dL - d1_v.squaredNorm() - d1.dot(f1 - p0);
  const double a11 = -d1.squaredNorm() * (1.0 / m1 + kappa);
  if (hook_) {
    const double a12 = d1.dot(d2) / m1;
    const double a22 = -d2.squaredNorm() * (1.0 / m1 + 1.0 / m2);
    const double b2 = -d2_v.squaredNorm() - d2.dot(f2 - f1);
    const double det = a11 * a22 - a12 * a12;
    tau1 = (b1 * a22 - a12 * b2) / det;
    tau2 = (a11 * b2 - a12 * b1) / det;
  } else {
    tau1 = b1 / a11;
  }
  Map<Eigen::Matrix<double, kLoadStates, 1>> ds(dx);
  ds.setZero();
  ds.segment<3>(kHookR) = v1;
  ds.segment<3>(kHookV) = f1 + (-tau1 * d1 + tau2 * d2) / m1;
  if (hook_) {
    ds.segment<3>(kPayloadR) = v2;
    ds.segment<3>(kPayloadV) = f2 - tau2 * d2 / m2;
  }
  if (flexible_) {
    ds.segment<3>(kTipD) = delta_v;
    ds.segment<3>(kTipDV) = p0 + kappa * tau1 * d1 - tip.a;
  }
}

void HangingLoad::project(const TipKinematics& tip, const JointMotion& cable_motion,
                          double* x) const {
  Map<Vector3d> r1(x + kHookR), v1(x + kHookV), r2(x + kPayloadR), v2(x + kPayloadV);
  const Vector3d p = tip.r + Map<const Vector3d>(x + kTipD);
  const Vector3d p_v = tip.v + Map<const Vector3d>(x + kTipDV);
  // Onto |d1| = L and d1.d1' = L L'.
  const Vector3d u1 = (r1 - p).normalized();
  r1 = p + cable_motion.position * u1;
  const Vector3d rel1 = v1 - p_v;
  v1 = p_v + cable_motion.rate * u1 + (rel1 - rel1.dot(u1) * u1);
  if (!hook_) return;
  // Onto |d2| = rigging and d2.d2' = 0.
  const Vector3d u2 = (r2 - r1).normalized();
  r2 = r1 + rigging_m_ * u2;
  const Vector3d rel2 = v2 - v1;
  v2 = v1 + (rel2 - rel2.dot(u2) * u2);
}

}  // namespace independent_crane::detail
