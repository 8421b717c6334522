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
  EXPECT_NEAR(p.rate_at(2.0), b.peak_rate(), 1e-12);
}

}  // namespace
}  // namespace swingfree
