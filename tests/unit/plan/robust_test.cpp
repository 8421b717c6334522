// Robust option: over cable lengths ±10 % the worst case is reported and beats the worst case of
// the maneuver optimized for the nominal length only.
#include <gtest/gtest.h>

#include <algorithm>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

TEST(Robust, WorstCaseOverTheCableIntervalIsLowerThanTheNominalPlans) {
  const ManeuverRequest nominal = test::paper_case(paper_servo_model(), Saturation::allowed, 4.7);
  ManeuverRequest robust = nominal;
  robust.robust_cable_m = CableInterval{0.9, 1.1};
  const ManeuverResult plain = optimize(nominal);
  const ManeuverResult res = optimize(robust);
  ASSERT_TRUE(res.robust.has_value());
  EXPECT_FALSE(plain.robust.has_value());
  ASSERT_EQ(res.robust->cable_lengths_m, (std::vector<double>{0.9, 1.0, 1.1}));

  double worst_robust = 0.0, worst_plain = 0.0;
  for (double cable : res.robust->cable_lengths_m) {
    worst_robust = std::max(worst_robust, evaluate_plan_at_cable(nominal, res.plan, nominal.model,
                                                                 cable)
                                              .max_residual_fraction_pct());
    worst_plain = std::max(worst_plain, evaluate_plan_at_cable(nominal, plain.plan, nominal.model,
                                                               cable)
                                            .max_residual_fraction_pct());
  }
  EXPECT_DOUBLE_EQ(res.robust->worst_residual_fraction_pct, worst_robust);
  EXPECT_LT(worst_robust, worst_plain);
}

}  // namespace
}  // namespace swingfree
