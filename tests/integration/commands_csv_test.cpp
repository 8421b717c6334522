#include "swingfree/server/commands_csv.hpp"

#include <gtest/gtest.h>

namespace swingfree::server {
namespace {

TEST(CommandsCsv, WritesTheFirstFourRunLogColumns) {
  const nlohmann::json result = {
      {"commands",
       {{"sample_hz", 10},
        {"t", {0.0, 0.1}},
        {"slew_rate", {0.0, 1.5}},
        {"luff_rate", {0.0, -0.25}},
        {"hoist_rate", {0.0, 0.001}}}}};
  EXPECT_EQ(commands_csv(result),
            "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n"
            "0,0,0,0\n"
            "0.1,1.5,-0.25,0.001\n");
}

TEST(CommandsCsv, NamesTheFaultyColumn) {
  const nlohmann::json result = {
      {"commands", {{"t", {0.0, 0.1}}, {"slew_rate", {0.0}}, {"luff_rate", {0, 0}},
                    {"hoist_rate", {0, 0}}}}};
  try {
    commands_csv(result);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "maneuver result: commands.slew_rate is not an array as long as commands.t");
  }
  EXPECT_THROW(commands_csv(nlohmann::json::object()), std::runtime_error);
}

}  // namespace
}  // namespace swingfree::server
