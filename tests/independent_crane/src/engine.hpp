// The independent engine's state and its derivative: three drive chains and the hanging load.
#pragma once

#include <Eigen/Dense>
#include <array>

#include "drive.hpp"
#include "load.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace independent_crane::detail {

inline constexpr int kAxes = 3;
inline constexpr int kLoadBase = kAxes * kDriveStates;
inline constexpr int kStates = kLoadBase + kLoadStates;
using State = Eigen::Matrix<double, kStates, 1>;

// What the sensors see at an instant: the joints (rad, rad, m) and the cable's swing angles.
struct Observation {
  std::array<double, kAxes> joint{};
  double swing_tangential_rad{0.0}, swing_radial_rad{0.0};
};

class Engine {
 public:
  Engine(const Crane& crane, const swingfree::JointCommands& commands,
         const swingfree::StartConfiguration& start);
  State rest() const;
  State derivative(double t, const State& x) const;
  // Back onto the cable and rigging constraints.
  void project(double t, State& x) const;
  Observation observe(double t, const State& x) const;

 private:
  struct Joints {
    std::array<JointMotion, kAxes> q;
    TipKinematics tip;
    JointMotion cable;
  };
  Joints joints(double t, const State& x, State* dx) const;

  const Crane& crane_;
  const swingfree::JointCommands& commands_;
  std::array<AxisDrive, kAxes> drives_;
  HangingLoad load_;
};

}  // namespace independent_crane::detail
