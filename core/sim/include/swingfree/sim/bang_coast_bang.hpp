// Bang-coast-bang acceleration basis function (seed Fig. 3, Table 3): constant acceleration for
// tp1, coast at the peak rate, constant deceleration for tp2, at rest from tf on. The moved
// distance fixes the peak rate: distance / (tf - tp1/2 - tp2/2).
#pragma once

#include "swingfree/sim/rate_profile.hpp"

namespace swingfree {

struct BangCoastBang {
  double tp1_s{0.0};
  double tp2_s{0.0};
  double tf_s{0.0};
  double distance{0.0};  // rad (slew, luff) or m (hoist)

  // From the end of the first pulse to the start of the second (the profile's knots tp1 and
  // tf - tp2), so that it is negative exactly when the knots are out of order; tf - tp1 - tp2
  // rounds differently and may not be.
  double coast_s() const { return (tf_s - tp2_s) - tp1_s; }
  double peak_rate() const;
  // tp1, tp2 >= 0, coast >= 0 and tf > 0: the conditions under which the profile exists.
  bool valid() const;
  RateProfile to_rate_profile() const;
};

}  // namespace swingfree
