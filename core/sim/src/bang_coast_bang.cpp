#include "swingfree/sim/bang_coast_bang.hpp"

namespace swingfree {

double BangCoastBang::peak_rate() const {
  return distance / (tf_s - 0.5 * tp1_s - 0.5 * tp2_s);
}

bool BangCoastBang::valid() const {
  return tp1_s >= 0.0 && tp2_s >= 0.0 && tf_s > 0.0 && coast_s() >= 0.0 &&
         tf_s - 0.5 * tp1_s - 0.5 * tp2_s > 0.0;
}

RateProfile BangCoastBang::to_rate_profile() const {
  const double v = peak_rate();
  return RateProfile({0.0, tp1_s, tf_s - tp2_s, tf_s}, {0.0, v, v, 0.0});
}

}  // namespace swingfree
