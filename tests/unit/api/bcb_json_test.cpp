#include "swingfree/api/bcb_json.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "expect_input_error.hpp"

namespace swingfree::api {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

TEST(BcbJson, PaperSpecGivesTrapezoidRates) {
  const JointCommands c = bcb_commands_from_text(R"({
      "slew": {"tp1": 1.73, "tp2": 2.58, "tf": 4.66, "dist": 40.0},
      "luff": {"tp1": 1.59, "tp2": 1.28, "tf": 3.47, "dist": -30.0}})");
  // Peak rate dist / (tf - tp1/2 - tp2/2) during the coast, zero after tf, distance reached.
  const double slew_peak = 40 * kRadPerDeg / (4.66 - 1.73 / 2 - 2.58 / 2);
  EXPECT_NEAR(c.of(Axis::slew).rate_at(2.0), slew_peak, 1e-12);
  EXPECT_NEAR(c.of(Axis::slew).rate_at(1.73 / 2), slew_peak / 2, 1e-12);
  EXPECT_EQ(c.of(Axis::slew).rate_at(5.0), 0.0);
  EXPECT_NEAR(c.of(Axis::slew).integral_to(10.0), 40 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(c.of(Axis::luff).integral_to(10.0), -30 * kRadPerDeg, 1e-12);
  EXPECT_TRUE(c.of(Axis::hoist).empty());
  EXPECT_DOUBLE_EQ(c.end_time_s(), 4.66);
}

TEST(BcbJson, HoistDistanceInMetres) {
  const JointCommands c =
      bcb_commands_from_text(R"({"hoist": {"tp1": 1, "tp2": 1, "tf": 2, "dist": -0.25}})");
  EXPECT_NEAR(c.of(Axis::hoist).integral_to(3.0), -0.25, 1e-15);
  EXPECT_NEAR(c.of(Axis::hoist).rate_at(1.0), -0.25, 1e-15);  // no coast: peak dist / (tf/2)
}

TEST(BcbJson, Errors) {
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"luff": {"tp1": 1, "tp2": 3, "tf": 3.5,
      "dist": 4}})"),
                     "out_of_range", "luff.tp2",
                     "tp1 + tp2 = 4 s exceeds tf = 3.5 s: the coast would be negative");
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"slew": {"tp1": -1, "tp2": 1, "tf": 3,
      "dist": 4}})"),
                     "out_of_range", "slew.tp1", "must be >= 0 s, got -1 s");
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"hoist": {"tp1": 0, "tp2": 0, "tf": 0,
      "dist": 4}})"),
                     "out_of_range", "hoist.tf", "must be > 0 s");
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"luff": {"tp1": 1, "tp2": 1, "dist": 4}})"),
                     "missing_field", "luff.tf", "required");
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"luff": {"tp1": 1, "tp2": 1, "tf": 3,
      "distance": 4}})"),
                     "unknown_field", "luff.distance", "known fields: tp1, tp2, tf, dist");
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"trolley": {}})"), "unknown_field", "trolley",
                     "known fields: slew, luff, hoist");
  EXPECT_INPUT_ERROR(bcb_commands_from_text(R"({"slew": {"tp1": "1", "tp2": 1, "tf": 3,
      "dist": 4}})"),
                     "wrong_type", "slew.tp1", "expected a number");
  EXPECT_INPUT_ERROR(bcb_commands_from_text("[]"), "wrong_type", "", "expected an object");
}

}  // namespace
}  // namespace swingfree::api
