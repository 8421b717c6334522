#include "swingfree/sim/shaped_step.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace swingfree {

namespace {

// The coast end as the fields give it.
double fields_coast_end_s(const ShapedStep& s) {
  return std::abs(s.distance) / s.speed + (1.0 - s.first_level) * s.first_s -
         s.last_level * s.last_s;
}

// A level step at level 1 runs at the coast speed, so it is part of the coast: its length
// changes only where its knots sit, not the command (a longer first step leaves the coast end
// where it is, a longer last one moves it back by as much). When the coast is shorter than such
// a step, its knots would come after the coast's end (a plain speed step with the shaped one's
// step lengths, for one); it is taken one ramp long then, the shortest step, which gives the
// same command with the knots in order. Any other step is as the fields say.
ShapedStep with_knots_in_order(ShapedStep s) {
  const auto coast_too_short = [&s] { return fields_coast_end_s(s) < s.first_s + s.ramp_s; };
  if (s.first_level == 1.0 && coast_too_short()) s.first_s = s.ramp_s;
  if (s.last_level == 1.0 && coast_too_short()) s.last_s = s.ramp_s;
  return s;
}

}  // namespace

double ShapedStep::coast_end_s() const { return fields_coast_end_s(with_knots_in_order(*this)); }

double ShapedStep::tf_s() const {
  const ShapedStep s = with_knots_in_order(*this);
  return fields_coast_end_s(s) + s.last_s + s.ramp_s + s.hold_s;
}

bool ShapedStep::valid() const {
  const ShapedStep s = with_knots_in_order(*this);
  const double t3 = fields_coast_end_s(s);
  return s.speed > 0.0 && s.ramp_s > 0.0 && s.first_level >= 0.0 && s.last_level >= 0.0 &&
         s.first_s >= s.ramp_s && s.last_s >= s.ramp_s && t3 >= s.first_s + s.ramp_s &&
         s.hold_s >= 0.0 && std::isfinite(t3);
}

RateProfile ShapedStep::to_rate_profile() const {
  const ShapedStep s = with_knots_in_order(*this);
  const double sign = s.distance < 0.0 ? -1.0 : 1.0;
  const double v = sign * s.speed;
  const double t3 = fields_coast_end_s(s);
  // Each ramp's area is the mean of its end levels times its length, so the travel is the one
  // coast_end_s() solved for.
  std::vector<double> t = {0.0, s.ramp_s,      s.first_s,     s.first_s + s.ramp_s,
                           t3,  t3 + s.ramp_s, t3 + s.last_s, t3 + s.last_s + s.ramp_s};
  std::vector<double> rate = {0.0, s.first_level * v, s.first_level * v, v, v, s.last_level * v,
                              s.last_level * v, 0.0};
  if (s.hold_s > 0.0) {
    t.push_back(s.tf_s());
    rate.push_back(0.0);
  }
  // A coast of exactly one ramp (a short move's fitting speed) ends on its first step's end but
  // for rounding.
  for (std::size_t k = 1; k < t.size(); ++k) t[k] = std::max(t[k], t[k - 1]);
  return RateProfile(std::move(t), std::move(rate));
}

}  // namespace swingfree
