#include "swingfree/sim/shaped_step.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace swingfree {

double ShapedStep::coast_end_s() const {
  return std::abs(distance) / speed + (1.0 - first_level) * first_s - last_level * last_s;
}

bool ShapedStep::valid() const {
  const double t3 = coast_end_s();
  return speed > 0.0 && ramp_s > 0.0 && first_level >= 0.0 && last_level >= 0.0 &&
         first_s >= ramp_s && last_s >= ramp_s && t3 >= first_s + ramp_s && hold_s >= 0.0 &&
         std::isfinite(t3);
}

RateProfile ShapedStep::to_rate_profile() const {
  const double sign = distance < 0.0 ? -1.0 : 1.0;
  const double v = sign * speed;
  const double t3 = coast_end_s();
  // Each ramp's area is the mean of its end levels times its length, so the travel is the one
  // coast_end_s() solved for.
  std::vector<double> t = {0.0, ramp_s, first_s, first_s + ramp_s, t3, t3 + ramp_s, t3 + last_s,
                           t3 + last_s + ramp_s};
  std::vector<double> rate = {0.0, first_level * v, first_level * v, v, v, last_level * v,
                              last_level * v, 0.0};
  if (hold_s > 0.0) {
    t.push_back(tf_s());
    rate.push_back(0.0);
  }
  return RateProfile(std::move(t), std::move(rate));
}

}  // namespace swingfree
