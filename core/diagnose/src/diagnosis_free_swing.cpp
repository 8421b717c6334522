#include "diagnosis_free_swing.hpp"

#include <Eigen/Dense>  // IWYU pragma: keep
#include <array>
#include <cmath>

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
  // The model's mode: its swing of both channels (the spherical pendulum couples them) and their
  // rates, plus a constant and a drift.
  Eigen::MatrixXd basis(m, 6);
  for (int c = 0; c < 2; ++c) {
    const SmoothedSignal s = smooth_local_quadratic(*model_swing[c], run.sample_hz, 2);
    for (std::size_t k = 0; k < m; ++k) {
      basis(k, 2 * c) = (*model_swing[c])[first + k];
      basis(k, 2 * c + 1) = s.rate[first + k];
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    basis(k, 4) = 1.0;
    basis(k, 5) = static_cast<double>(k) / run.sample_hz;
  }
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
