// The hanging load of the independent engine in Cartesian world coordinates: the hook (or the
// payload itself) as a point mass held at the cable's length from the boom tip by a constraint
// force, optionally a payload on a rigging below the hook (a second constraint) and an elastic
// boom tip. The tensions follow from the constraints' second derivatives, a 2 x 2 linear system;
// after each step the masses are projected back onto the constraints.
#pragma once

#include <Eigen/Dense>

#include "drive.hpp"
#include "independent_crane/crane.hpp"

namespace independent_crane::detail {

// The rigid boom tip in the world frame, at (pivot_offset + Lb cos luff) from the slew axis in the
// slew direction and Lb sin luff above the pivot.
struct TipKinematics {
  Eigen::Vector3d r, v, a;
};
TipKinematics rigid_tip(const swingfree::CraneGeometry& g, const JointMotion& slew,
                        const JointMotion& luff);

// States: hook position and velocity, payload position and velocity, tip deflection and its rate.
enum LoadState { kHookR = 0, kHookV = 3, kPayloadR = 6, kPayloadV = 9, kTipD = 12, kTipDV = 15, kLoadStates = 18 };

class HangingLoad {
 public:
  explicit HangingLoad(const Crane& crane);
  // At rest under gravity and wind, the tip sagged under the load's weight; the load moves with
  // the tip and turns with the slewing frame (joints that creep from the start, on a bias, carry it
  // along): the swing angles start still.
  void rest(const TipKinematics& tip, const JointMotion& cable, double slew_rate, double* x) const;
  void derivative(const TipKinematics& tip, const JointMotion& cable, const double* x,
                  double* dx) const;
  void project(const TipKinematics& tip, const JointMotion& cable, double* x) const;
  // The cable, boom tip -> hook, in the world frame.
  Eigen::Vector3d cable(const TipKinematics& tip, const double* x) const;

 private:
  Eigen::Vector3d applied(const Eigen::Vector3d& v, const Eigen::Vector3d& v_anchor) const;

  swingfree::Effects fx_;
  Eigen::Vector3d gravity_wind_;
  bool hook_, flexible_;
  double rigging_m_;
  double hook_mass_, payload_mass_;  // shares of the hanging mass (1 without a hook: all hook)
  double tip_compliance_;            // hanging mass / tip mass
  double tip_w_, tip_zeta_;
};

}  // namespace independent_crane::detail
