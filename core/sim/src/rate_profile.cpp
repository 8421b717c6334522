#include "swingfree/sim/rate_profile.hpp"

#include <algorithm>
#include <cassert>
#include <utility>

namespace swingfree {

RateProfile::RateProfile(std::vector<double> t_s, std::vector<double> rate)
    : t_s_(std::move(t_s)), rate_(std::move(rate)) {
  assert(t_s_.size() == rate_.size());
  assert(std::is_sorted(t_s_.begin(), t_s_.end()));
  integral_.resize(t_s_.size());
  double sum = 0.0;
  for (std::size_t k = 0; k < t_s_.size(); ++k) {
    if (k > 0) sum += 0.5 * (rate_[k - 1] + rate_[k]) * (t_s_[k] - t_s_[k - 1]);
    integral_[k] = sum;
  }
}

RateSegment RateProfile::segment_at(double t_s) const {
  // Index of the last knot at or before t (the later of two knots at one time).
  const auto it = std::upper_bound(t_s_.begin(), t_s_.end(), t_s);
  if (it == t_s_.begin()) return RateSegment{0.0, 0.0, 0.0, 0.0};
  const std::size_t k = static_cast<std::size_t>(it - t_s_.begin()) - 1;
  if (k + 1 == t_s_.size()) return RateSegment{t_s_[k], 0.0, 0.0, integral_[k]};
  const double span = t_s_[k + 1] - t_s_[k];
  const double slope = (rate_[k + 1] - rate_[k]) / span;
  return RateSegment{t_s_[k], rate_[k], slope, integral_[k]};
}

double JointCommands::end_time_s() const {
  double end = 0.0;
  for (const RateProfile& p : axis) end = std::max(end, p.end_time_s());
  return end;
}

}  // namespace swingfree
