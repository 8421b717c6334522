#include "diagnosis_own_mode.hpp"

#include <array>
#include <vector>

namespace swingfree::detail {

Eigen::MatrixXd own_mode_basis(const RunSignals& replay, double sample_hz, std::size_t first,
                               std::size_t m, bool drifting) {
  const std::array<const std::vector<double>*, 2> swing = {&replay.swing_tangential_rad,
                                                          &replay.swing_radial_rad};
  const int per_channel = drifting ? 4 : 2;
  Eigen::MatrixXd basis(m, 2 * per_channel + 2);
  for (int c = 0; c < 2; ++c) {
    const SmoothedSignal s = smooth_local_quadratic(*swing[c], sample_hz, 2);
    for (std::size_t k = 0; k < m; ++k) {
      const double t = static_cast<double>(first + k) / sample_hz;
      const double value = (*swing[c])[first + k], rate = s.rate[first + k];
      basis(k, per_channel * c) = value;
      basis(k, per_channel * c + 1) = rate;
      if (drifting) {
        basis(k, per_channel * c + 2) = t * value;
        basis(k, per_channel * c + 3) = t * rate;
      }
    }
  }
  for (std::size_t k = 0; k < m; ++k) {
    basis(k, 2 * per_channel) = 1.0;
    basis(k, 2 * per_channel + 1) = static_cast<double>(k) / sample_hz;
  }
  return basis;
}

}  // namespace swingfree::detail
