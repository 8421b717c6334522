#include "swingfree/api/start_configuration.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "expect_input_error.hpp"

namespace swingfree::api {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TEST(StartConfiguration, ConvertsDegreesToRadians) {
  const StartConfiguration s = start_configuration(-15, 48, 1.15);
  EXPECT_NEAR(s.slew_rad, -15 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(s.luff_rad, 48 * kRadPerDeg, 1e-15);
  EXPECT_EQ(s.cable_m, 1.15);
}

TEST(StartConfiguration, LuffStrictlyInsideTheQuadrantCablePositive) {
  EXPECT_INPUT_ERROR(start_configuration(0, 95, 1), "out_of_range", "start.luff",
                     "must be in (0, 90) deg, got 95 deg");
  EXPECT_INPUT_ERROR(start_configuration(0, 90, 1), "out_of_range", "start.luff", "(0, 90)");
  EXPECT_INPUT_ERROR(start_configuration(0, 0, 1), "out_of_range", "start.luff", "(0, 90)");
  EXPECT_INPUT_ERROR(start_configuration(0, 45, 0, "end"), "out_of_range", "end.hoist",
                     "must be > 0 m, got 0 m");
  EXPECT_INPUT_ERROR(start_configuration(std::numeric_limits<double>::quiet_NaN(), 45, 1),
                     "not_finite", "start.slew", "finite");
}

TEST(StartConfiguration, FromJson) {
  const StartConfiguration s =
      start_configuration_from_json(nlohmann::json::parse(R"({"slew": 10, "luff": 30, "hoist": 2})"));
  EXPECT_NEAR(s.luff_rad, 30 * kRadPerDeg, 1e-15);
  EXPECT_INPUT_ERROR(start_configuration_from_json(nlohmann::json::parse(R"({"slew": 10, "luff": 30})")),
                     "missing_field", "start.hoist", "required");
  EXPECT_INPUT_ERROR(start_configuration_from_json(nlohmann::json::parse(R"({"slew": 10, "luff": 30, "hoist": 1, "x": 0})")),
                     "unknown_field", "start.x", "unknown field");
}

TEST(CommandedCable, MustStayPositive) {
  const StartConfiguration start{0.0, 0.5, 1.0};
  JointCommands c;
  // Pays in at 0.5 m/s for 1 s then out: shortest, 0.5 m, where the rate changes sign at t = 1.
  c.of(Axis::hoist) = RateProfile({0.0, 2.0}, {-1.0, 1.0});
  EXPECT_NO_THROW(check_commanded_cable(c, start, "hoist"));
  c.of(Axis::hoist) = RateProfile({0.0, 4.0}, {-2.0, 2.0});  // 1 m - 2 m at t = 2 s
  EXPECT_INPUT_ERROR(check_commanded_cable(c, start, "cmd.csv"), "out_of_range", "cmd.csv",
                     "shorten the cable from 1 m to -1 m at t = 2 s");
  c.of(Axis::hoist) = RateProfile({0.0, 1.0}, {-1.0, -1.0});  // ends at 0 m
  EXPECT_INPUT_ERROR(check_commanded_cable(c, start, "x"), "out_of_range", "x", "to 0 m at t = 1 s");
}

}  // namespace
}  // namespace swingfree::api
