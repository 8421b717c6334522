// A compliance between the boom tip and the load that the model lacks, seen during the motion.
// A mode above the pendulum's (an elastic boom tip: a mass on a spring at the cable's top) lets
// the cable's top lag the rigid tip by c times the tip's acceleration below its frequency
// (c = (1 + load / tip mass) / w_tip^2); its first mode is only a longer pendulum, which a cable
// length offset mimics, but the lag during the motion is in no payload effect of the library.
#pragma once

#include <Eigen/Dense>  // IWYU pragma: keep
#include <array>
#include <cstddef>
#include <vector>

#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree::detail {

// Normal equations of the remainder's regression on the compliance of the two axes that move
// the boom tip (slew, luff), of one run or summed over runs.
struct TipComplianceSums {
  Eigen::Matrix2d gram = Eigen::Matrix2d::Zero();
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  std::size_t count{0};  // samples, both channels
  void add(const TipComplianceSums& o);
};

// One run: the payload-stage remainder (the measured swing minus the model's swing replayed on
// the measured joints), both channels over the whole run, against the swing the model gives when
// the cable's top lags each axis' rigid motion by 1 s^2 times that axis' acceleration. Both are
// first freed of what the model's own mode can be (own_mode_basis, drifting) and of the replay's
// own error from smoothing the joints (the swing replayed on the joints smoothed twice minus once,
// any amplitude). Empty when the replay diverges.
TipComplianceSums tip_compliance_sums(const CraneModel& model, const MeasuredRun& run);

// The fit over runs: the compliance per axis (s^2; positive when the cable's top lags the boom)
// pooled over every run, and the RMS of the swing it explains on runs it was not fitted on (rad):
// each run's share from the compliance of the others, so that a lag that differs from run to run
// (a replay error, not a property of the crane) explains little.
struct TipCompliance {
  std::array<double, 2> compliance_s2{};  // slew, luff
  double swing_rms_rad{0.0};
};
TipCompliance fit_tip_compliance(const std::vector<TipComplianceSums>& runs);

}  // namespace swingfree::detail
