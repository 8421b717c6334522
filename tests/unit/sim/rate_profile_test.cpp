#include "swingfree/sim/rate_profile.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace swingfree
