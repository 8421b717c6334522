// Joint-rate commands read straight from their knots: linear between knots, zero before the first
// and after the last, the later piece at a knot shared by two (a jump). The engine's own reading
// of the run-log convention.
#pragma once

#include <algorithm>
#include <cstddef>

#include "swingfree/sim/rate_profile.hpp"

namespace independent_crane::detail {

struct CommandPiece {
  double rate{0.0};
  double slope{0.0};
};

inline CommandPiece command_at(const swingfree::RateProfile& p, double t_s) {
  const auto& t = p.knot_times_s();
  const auto& r = p.knot_rates();
  if (t.empty() || t_s < t.front() || t_s >= t.back()) return {};
  // The last knot at or before t_s; its piece runs to the next knot.
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), t_s) - t.begin()) - 1;
  const double span = t[i + 1] - t[i];
  const double slope = span > 0.0 ? (r[i + 1] - r[i]) / span : 0.0;
  return {r[i] + slope * (t_s - t[i]), slope};
}

}  // namespace independent_crane::detail
