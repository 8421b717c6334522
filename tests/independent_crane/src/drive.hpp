// One joint's drive chain in the independent engine: the command through transport delay,
// dead-band, bias, rate limit and lag, then the servo (seed eqs 4-10 on the motor side, with
// coulomb friction) or an ideal actuator, a gear-ratio error, and backlash as a gear whose flanks
// push a joint of its own inertia through a stiff, damped contact once the play is taken up.
#pragma once

#include "independent_crane/crane.hpp"
#include "swingfree/sim/rate_profile.hpp"

namespace independent_crane::detail {

// States of one axis, in this order.
enum DriveState { kMotorAngle, kMotorRate, kTravel, kLagged, kJoint, kJointRate, kDriveStates };

struct JointMotion {
  double position, rate, acc;
};

class AxisDrive {
 public:
  AxisDrive(const swingfree::CraneModel& model, int axis, double start);
  // The states at rest at t = 0.
  void rest(double* s) const;
  // The joint's motion at t and the derivatives of the axis' states s.
  JointMotion motion(const swingfree::RateProfile& command, double t, const double* s,
                     double* ds) const;

 private:
  double motor_voltage(double ref_rate, const double* s) const;
  JointMotion through_backlash(const JointMotion& drive, const double* s, double* ds) const;

  bool servo_;
  swingfree::ServoParams p_;
  swingfree::AxisEffects e_;
  double joint_per_motor_;  // 1/N, drum radius / N for the hoist
  double rest_error_rad_;   // commanded minus motor angle held at rest
  double start_;
};

}  // namespace independent_crane::detail
