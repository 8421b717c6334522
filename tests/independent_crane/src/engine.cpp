#include "engine.hpp"

#include <cmath>

namespace independent_crane::detail {

Engine::Engine(const Crane& crane, const swingfree::JointCommands& commands,
               const swingfree::StartConfiguration& start)
    : crane_(crane),
      commands_(commands),
      drives_{AxisDrive(crane.model, 0, start.slew_rad), AxisDrive(crane.model, 1, start.luff_rad),
              AxisDrive(crane.model, 2, start.cable_m)},
      load_(crane) {}

Engine::Joints Engine::joints(double t, const State& x, State* dx) const {
  Joints j;
  double scratch[kDriveStates];
  for (int a = 0; a < kAxes; ++a) {
    double* ds = dx != nullptr ? dx->data() + a * kDriveStates : scratch;
    j.q[a] = drives_[a].motion(commands_.axis[a], t, x.data() + a * kDriveStates, ds);
  }
  j.tip = rigid_tip(crane_.model.geometry, j.q[0], j.q[1]);
  // The pendulum is the true cable, offset from what the hoist encoder reports.
  j.cable = j.q[2];
  j.cable.position += crane_.model.effects.cable_length_offset_m;
  return j;
}

State Engine::rest() const {
  State x = State::Zero();
  for (int a = 0; a < kAxes; ++a) drives_[a].rest(x.data() + a * kDriveStates);
  const Joints j = joints(0.0, x, nullptr);
  load_.rest(j.tip, j.cable, j.q[0].rate, x.data() + kLoadBase);
  return x;
}

State Engine::derivative(double t, const State& x) const {
  State dx;
  const Joints j = joints(t, x, &dx);
  load_.derivative(j.tip, j.cable, x.data() + kLoadBase, dx.data() + kLoadBase);
  return dx;
}

void Engine::project(double t, State& x) const {
  const Joints j = joints(t, x, nullptr);
  load_.project(j.tip, j.cable, x.data() + kLoadBase);
}

Observation Engine::observe(double t, const State& x) const {
  const Joints j = joints(t, x, nullptr);
  Observation o;
  for (int a = 0; a < kAxes; ++a) o.joint[a] = j.q[a].position;
  // Swing angles of the cable in the slewing frame (docs/conventions.md).
  const Eigen::Vector3d u = load_.cable(j.tip, x.data() + kLoadBase).normalized();
  const double slew = j.q[0].position;
  const Eigen::Vector3d e_r(std::cos(slew), std::sin(slew), 0.0);
  const Eigen::Vector3d e_t(-std::sin(slew), std::cos(slew), 0.0);
  o.swing_tangential_rad = std::asin(u.dot(e_t));
  o.swing_radial_rad = std::atan2(u.dot(e_r), -u.z());
  return o;
}

}  // namespace independent_crane::detail
