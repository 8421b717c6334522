#include "diagnosis_free_swing.hpp"

#include <Eigen/Dense>  // IWYU pragma: keep
#include <array>
#include <cmath>

#include "diagnosis_own_mode.hpp"
#include "swingfree/diagnose/diagnosis_stages.hpp"

namespace swingfree::detail {

namespace {

constexpr double kSettleAfterCommand_s = 0.2;  // twice the joint smoothing half-width
constexpr double kMinFreeSwing_s = 2.0;         // about one period of a 1 m pendulum

}  // namespace

FreeSwingRemainder free_swing_remainder(const CraneModel& model, const MeasuredRun& run) {
  const std::size_t n = run.size();
  const auto first = static_cast<std::size_t>(
      std::ceil((commands_end_s(run.commands) + kSettleAfterCommand_s) * run.sample_hz));
  if (first >= n || (n - first) / run.sample_hz < kMinFreeSwing_s) return {};
  const RunSignals replay = replay_signals(model, smoothed_motion(run).path);
  if (!replay.completed) return {};
  const std::array<const std::vector<double>*, 2> model_swing = {&replay.swing_tangential_rad,
                                                                &replay.swing_radial_rad};
  const std::array<const std::vector<double>*, 2> measured = {&run.swing_tangential_rad,
                                                             &run.swing_radial_rad};
  const std::size_t m = n - first;
  const Eigen::MatrixXd basis = own_mode_basis(replay, run.sample_hz, first, m, false);
  const auto qr = basis.colPivHouseholderQr();
  FreeSwingRemainder out;
  for (int c = 0; c < 2; ++c) {
    Eigen::VectorXd e(m);
    for (std::size_t k = 0; k < m; ++k) {
      e(k) = (*model_swing[c])[first + k] - (*measured[c])[first + k];
    }
    const Eigen::VectorXd left = e - basis * qr.solve(e);
    out.sse_rad2 += left.squaredNorm();
    out.count += m;
  }
  return out;
}

}  // namespace swingfree::detail
