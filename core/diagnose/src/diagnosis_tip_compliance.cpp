#include "diagnosis_tip_compliance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "diagnosis_own_mode.hpp"

namespace swingfree::detail {

namespace {

// The probe lag per unit acceleration: small enough for the replay to respond linearly
// (1e-3 s^2 at 1 rad/s^2 moves the cable's top by a milliradian of the joint).
constexpr double kProbeCompliance_s2 = 1e-3;
constexpr Axis kTipAxes[] = {Axis::slew, Axis::luff};

// Both swing channels of a replay stacked.
Eigen::VectorXd stacked(const RunSignals& s) {
  const std::size_t n = s.swing_tangential_rad.size();
  Eigen::VectorXd out(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    out(k) = s.swing_tangential_rad[k];
    out(n + k) = s.swing_radial_rad[k];
  }
  return out;
}

// The compliance that fits the sums; an axis no run moves has no column, and the
// pseudo-inverse leaves its compliance at zero.
Eigen::Vector2d solve(const TipComplianceSums& s) {
  return s.gram.completeOrthogonalDecomposition().solve(s.moment);
}

}  // namespace

void TipComplianceSums::add(const TipComplianceSums& o) {
  gram += o.gram;
  moment += o.moment;
  count += o.count;
}

TipComplianceSums tip_compliance_sums(const CraneModel& model, const MeasuredRun& run) {
  const std::size_t n = run.size();
  const MeasuredMotion motion = smoothed_motion(run);
  const RunSignals replay = replay_signals(model, motion.path);
  if (!replay.completed) return {};
  const Eigen::VectorXd base = stacked(replay);

  // Nuisance: the own mode per channel, and each joint's smoothing error (both channels alike).
  const Eigen::MatrixXd own = own_mode_basis(replay, run.sample_hz, 0, n, true);
  const auto w = own.cols();
  Eigen::MatrixXd nuisance = Eigen::MatrixXd::Zero(2 * n, 2 * w + kAxisCount);
  nuisance.block(0, 0, n, w) = own;
  nuisance.block(n, w, n, w) = own;
  for (int a = 0; a < kAxisCount; ++a) {
    JointPath twice = motion.path;
    twice.position[a] = smooth_joint(twice.position[a], run.sample_hz).value;
    const RunSignals smoothed_again = replay_signals(model, twice);
    if (!smoothed_again.completed) return {};
    nuisance.col(2 * w + a) = stacked(smoothed_again) - base;
  }

  Eigen::MatrixXd probes = Eigen::MatrixXd::Zero(2 * n, 2);
  for (int i = 0; i < 2; ++i) {
    const int a = static_cast<int>(kTipAxes[i]);
    const std::vector<double> acc = smooth_joint(motion.rate[a], run.sample_hz).rate;
    JointPath lagged = motion.path;
    for (std::size_t k = 0; k < n; ++k) lagged.position[a][k] -= kProbeCompliance_s2 * acc[k];
    const RunSignals probe = replay_signals(model, lagged);
    if (!probe.completed) return {};
    probes.col(i) = (stacked(probe) - base) / kProbeCompliance_s2;
  }
  Eigen::VectorXd remainder(2 * n);
  remainder << Eigen::Map<const Eigen::VectorXd>(run.swing_tangential_rad.data(), n),
      Eigen::Map<const Eigen::VectorXd>(run.swing_radial_rad.data(), n);
  remainder -= base;

  // Frisch-Waugh: regress what the nuisance leaves of the remainder on what it leaves of the
  // probes, so that runs pool with a compliance of their own crane, not of their own run.
  const auto qr = nuisance.colPivHouseholderQr();
  const Eigen::VectorXd e = remainder - nuisance * qr.solve(remainder);
  const Eigen::MatrixXd r = probes - nuisance * qr.solve(probes);
  TipComplianceSums out;
  out.gram = r.transpose() * r;
  out.moment = r.transpose() * e;
  out.count = 2 * n;
  return out;
}

TipCompliance fit_tip_compliance(const std::vector<TipComplianceSums>& runs) {
  TipComplianceSums all;
  for (const TipComplianceSums& r : runs) all.add(r);
  TipCompliance out;
  if (all.count == 0) return out;
  const Eigen::Vector2d c = solve(all);
  out.compliance_s2 = {c(0), c(1)};
  // Each run's loss drops by 2 c'm - c'G c with a compliance c fitted on the other runs.
  double explained = 0.0;
  for (const TipComplianceSums& r : runs) {
    TipComplianceSums others = all;
    others.gram -= r.gram;
    others.moment -= r.moment;
    const Eigen::Vector2d c_others = solve(others);
    explained += 2.0 * c_others.dot(r.moment) - c_others.dot(r.gram * c_others);
  }
  out.swing_rms_rad = std::sqrt(std::max(0.0, explained) / static_cast<double>(all.count));
  return out;
}

}  // namespace swingfree::detail
