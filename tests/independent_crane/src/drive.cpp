#include "drive.hpp"

#include <algorithm>
#include <cmath>

#include "command.hpp"

namespace independent_crane::detail {

namespace {

// Coulomb friction changes sign over this motor speed (a rounded sign, as a real brush and bearing
// friction does); narrower than the library's, so a fit sees a slightly different shape.
constexpr double kFrictionWidth_rad_s = 0.7;
// The backlash contact: the joint behind the gear is a mass on a stiff, critically damped flank
// once the play is taken up, and slows on its bearing friction while inside the play.
constexpr double kContactFrequency_rad_s = 2.0 * 3.141592653589793 * 8.0;
constexpr double kContactDampingRatio = 1.0;
constexpr double kBearingFriction_per_s = 12.0;

double dead_band(double v, double half_width) {
  return v > half_width ? v - half_width : v < -half_width ? v + half_width : 0.0;
}

}  // namespace

AxisDrive::AxisDrive(const swingfree::CraneModel& model, int axis, double start)
    : servo_(model.actuators.model == swingfree::ActuatorModel::servo),
      p_(model.actuators.servo[axis]),
      e_(model.effects.axis[axis]),
      start_(start) {
  const double joint_per_servo_rad = axis == 2 ? model.geometry.drum_radius_m : 1.0;
  joint_per_motor_ = joint_per_servo_rad / p_.gear_ratio;
  // At rest the motor voltage is zero: |KI e + Vb| within the dead-zone; the smallest such |e|.
  const double excess = std::abs(p_.v_bias_V) - p_.v_deadzone_V;
  rest_error_rad_ = servo_ && excess > 0.0 ? -std::copysign(excess, p_.v_bias_V) / p_.ki_V_per_rad : 0.0;
}

void AxisDrive::rest(double* s) const {
  std::fill(s, s + kDriveStates, 0.0);
  // A lag starts from the conditioned zero command (a bias passes it).
  s[kLagged] = std::clamp(e_.rate_bias, e_.rate_min, e_.rate_max);
}

double AxisDrive::motor_voltage(double ref_rate, const double* s) const {
  const double cmd_angle = rest_error_rad_ + s[kTravel] / joint_per_motor_;
  const double v_in = (p_.kp_V_s_per_rad + p_.kf_V_s_per_rad) * ref_rate / joint_per_motor_ -
                      p_.kp_V_s_per_rad * s[kMotorRate] +
                      p_.ki_V_per_rad * (cmd_angle - s[kMotorAngle]);
  const double v_c = std::clamp(v_in, p_.v_min_V, p_.v_max_V) + p_.v_bias_V;
  return dead_band(v_c, p_.v_deadzone_V) -
         e_.coulomb_friction_V * std::tanh(s[kMotorRate] / kFrictionWidth_rad_s);
}

JointMotion AxisDrive::through_backlash(const JointMotion& drive, const double* s,
                                        double* ds) const {
  const double w = kContactFrequency_rad_s;
  const double gap = drive.position - s[kJoint];
  const double squeeze = dead_band(gap, 0.5 * e_.backlash);
  const double contact_rate = squeeze != 0.0 ? drive.rate - s[kJointRate] : 0.0;
  const double acc = w * w * squeeze + 2.0 * kContactDampingRatio * w * contact_rate -
                     kBearingFriction_per_s * s[kJointRate];
  ds[kJoint] = s[kJointRate];
  ds[kJointRate] = acc;
  return {s[kJoint], s[kJointRate], acc};
}

JointMotion AxisDrive::motion(const swingfree::RateProfile& command, double t, const double* s,
                              double* ds) const {
  std::fill(ds, ds + kDriveStates, 0.0);
  // The command the drive sees: delayed, dead-band, bias, limited; lagged.
  const CommandPiece piece = command_at(command, t - e_.transport_delay_s);
  double rate = piece.rate, slope = piece.slope;
  if (e_.deadband > 0.0) {
    slope = std::abs(rate) > e_.deadband ? slope : 0.0;
    rate = dead_band(rate, e_.deadband);
  }
  rate += e_.rate_bias;
  if (rate >= e_.rate_max || rate <= e_.rate_min) {
    rate = std::clamp(rate, e_.rate_min, e_.rate_max);
    slope = 0.0;
  }
  if (e_.lag_s > 0.0) {
    ds[kLagged] = (rate - s[kLagged]) / e_.lag_s;
    rate = s[kLagged];
    slope = ds[kLagged];
  }
  ds[kTravel] = rate;

  JointMotion drive{s[kTravel], rate, slope};
  if (servo_) {
    const double motor_acc = (p_.km_rad_per_V_s * motor_voltage(rate, s) - s[kMotorRate]) / p_.tau_s;
    ds[kMotorAngle] = s[kMotorRate];
    ds[kMotorRate] = motor_acc;
    drive = {joint_per_motor_ * s[kMotorAngle], joint_per_motor_ * s[kMotorRate],
             joint_per_motor_ * motor_acc};
  }
  drive = {e_.scale * drive.position, e_.scale * drive.rate, e_.scale * drive.acc};
  JointMotion joint = e_.backlash > 0.0 ? through_backlash(drive, s, ds) : drive;
  joint.position += start_;
  return joint;
}

}  // namespace independent_crane::detail
