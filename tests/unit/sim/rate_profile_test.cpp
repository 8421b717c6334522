#include "swingfree/sim/rate_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "swingfree/sim/bang_coast_bang.hpp"

namespace swingfree {
namespace {

TEST(RateProfile, InterpolatesLinearlyAndIsZeroOutside) {
  const RateProfile p({0.0, 1.0, 3.0}, {0.0, 2.0, 0.0});
  EXPECT_DOUBLE_EQ(p.rate_at(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(p.rate_at(0.5), 1.0);
  EXPECT_DOUBLE_EQ(p.rate_at(2.0), 1.0);
  EXPECT_DOUBLE_EQ(p.rate_at(3.5), 0.0);
  // Triangle of base 3 and height 2.
  EXPECT_DOUBLE_EQ(p.integral_to(10.0), 3.0);
  EXPECT_DOUBLE_EQ(p.integral_to(1.0), 1.0);
}

TEST(BangCoastBang, ReachesItsDistance) {
  const BangCoastBang b{1.0, 0.5, 3.0, 2.0};
  ASSERT_TRUE(b.valid());
  const RateProfile p = b.to_rate_profile();
  EXPECT_NEAR(p.integral_to(b.tf_s), 2.0, 1e-12);
  // The trapezoid's area is v (tf - tp1/2 - tp2/2) = 2.25 v, so its peak is 2 / 2.25 = 8/9:
  // reached after tp1 = 1 s, held to tf - tp2 = 2.5 s, half of it halfway up and down.
  EXPECT_DOUBLE_EQ(b.peak_rate(), 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(p.rate_at(0.5), 4.0 / 9.0);
  EXPECT_DOUBLE_EQ(p.rate_at(1.0), 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(p.rate_at(2.0), 8.0 / 9.0);
  EXPECT_DOUBLE_EQ(p.rate_at(2.75), 4.0 / 9.0);
  EXPECT_DOUBLE_EQ(p.rate_at(3.0), 0.0);
}

// Pulses that fill tf to within a few ulps: valid() (and coast_s() >= 0, what the BCB reader
// checks) holds exactly when the profile's knots are in order, so a valid profile is one the
// RateProfile constructor accepts.
TEST(BangCoastBang, ValidExactlyWhenItsKnotsAreInOrder) {
  // tf - tp1 - tp2 is 0 here, but tf - tp2 rounds below tp1; and the other way round.
  const BangCoastBang overlapping{0.7403301486337065, 1.921899162809198, 2.6622293114429043, 1.0};
  EXPECT_LT(overlapping.tf_s - overlapping.tp2_s, overlapping.tp1_s);
  EXPECT_FALSE(overlapping.valid());
  EXPECT_LT(overlapping.coast_s(), 0.0);
  const BangCoastBang touching{3.2727656211305636, 0.3246485881563351, 3.5974142092868986, 1.0};
  EXPECT_GE(touching.tf_s - touching.tp2_s, touching.tp1_s);
  EXPECT_TRUE(touching.valid());

  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> ulps(-2, 2);
  int valid = 0, invalid = 0;
  for (int k = 0; k < 20000; ++k) {
    const double tf = 0.1 + 10.0 * u(rng), tp1 = tf * u(rng);
    double tp2 = tf - tp1;
    for (int n = ulps(rng); n != 0; n += n > 0 ? -1 : 1) tp2 = std::nextafter(tp2, n * 1e300);
    const BangCoastBang b{tp1, tp2, tf, 1.0};
    ASSERT_EQ(b.valid(), tf - tp2 >= tp1) << tp1 << " " << tp2 << " " << tf;
    if (!b.valid()) {
      ++invalid;
      continue;
    }
    ++valid;
    const RateProfile p = b.to_rate_profile();
    const std::vector<double>& t = p.knot_times_s();
    ASSERT_TRUE(std::is_sorted(t.begin(), t.end())) << tp1 << " " << tp2 << " " << tf;
  }
  EXPECT_GT(valid, 1000);
  EXPECT_GT(invalid, 1000);
}

}  // namespace
}  // namespace swingfree
