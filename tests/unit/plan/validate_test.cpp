// Invalid requests name the field and the reason; optimize() refuses them.
#include "swingfree/plan/maneuver.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

ManeuverRequest good() {
  return test::paper_case(paper_servo_model(), Saturation::allowed, 4.7);
}

void expect_single_issue(const ManeuverRequest& r, const std::string& field,
                         const std::string& message) {
  const std::vector<RequestIssue> issues = validate(r);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].field, field);
  EXPECT_EQ(issues[0].message, message);
}

TEST(Validate, ThePaperCaseIsValid) { EXPECT_TRUE(validate(good()).empty()); }

TEST(Validate, StartEqualToEnd) {
  ManeuverRequest r = good();
  r.end = r.start;
  expect_single_issue(r, "end", "equals start: there is nothing to move");
}

TEST(Validate, LuffOutsideZeroToNinety) {
  ManeuverRequest r = good();
  r.start.luff_rad = deg_to_rad(95.0);
  expect_single_issue(r, "start.luff", "must lie strictly between 0 and 90 deg, got 95 deg");
  r = good();
  r.end.luff_rad = 0.0;
  expect_single_issue(r, "end.luff", "must lie strictly between 0 and 90 deg, got 0 deg");
}

TEST(Validate, NegativeTolerances) {
  ManeuverRequest r = good();
  r.residual_tolerance_pct = -1.0;
  expect_single_issue(r, "options.residual_tolerance_pct", "must be a positive percentage, got -1");
  r = good();
  r.position_tolerance_rad = deg_to_rad(-0.5);
  expect_single_issue(r, "options.position_tolerance", "must be a positive angle, got -0.5 deg");
}

TEST(Validate, MaxDurationBelowTheKinematicBound) {
  // Slew 40 deg at its saturated speed of Km (Vmax + Vb - Vdz) / N = 145 * 9.32 / 100 deg/s.
  ManeuverRequest r = good();
  r.max_duration_s = 2.5;
  const double bound = 40.0 / (145.0 * 9.32 / 100.0);
  EXPECT_NEAR(kinematic_lower_bound_s(r), bound, 1e-9);
  char expected[200];
  std::snprintf(expected, sizeof expected,
                "2.500 s is below %.3f s, the time the slowest axis needs at its speed limit: no "
                "maneuver exists",
                bound);
  expect_single_issue(r, "options.max_duration", expected);
  // Avoiding saturation lowers the speed limit to 90 %.
  r.saturation = Saturation::avoid;
  r.max_duration_s = 3.1;
  EXPECT_NEAR(kinematic_lower_bound_s(r), bound / kLinearRangeFraction, 1e-9);
  ASSERT_EQ(validate(r).size(), 1u);
  EXPECT_EQ(validate(r)[0].field, "options.max_duration");
}

TEST(Validate, RobustIntervalAndSampleRate) {
  ManeuverRequest r = good();
  r.robust_cable_m = CableInterval{1.1, 0.9};
  expect_single_issue(r, "options.robust_cable_length",
                      "must be [lo, hi] with 0 < lo < hi, got [1.1, 0.9] m");
  r = good();
  r.sample_hz = 0.0;
  expect_single_issue(r, "options.sample_hz", "must lie in (0, 10000] Hz, got 0");
}

TEST(Validate, ReportsEveryIssue) {
  ManeuverRequest r = good();
  r.start.luff_rad = deg_to_rad(120.0);
  r.residual_tolerance_pct = -2.0;
  r.sample_hz = -1.0;
  EXPECT_EQ(validate(r).size(), 3u);
}

TEST(Validate, OptimizeRefusesAnInvalidRequest) {
  ManeuverRequest r = good();
  r.end = r.start;
  try {
    optimize(r);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "invalid maneuver request: end: equals start: there is nothing to move");
  }
}

}  // namespace
}  // namespace swingfree
