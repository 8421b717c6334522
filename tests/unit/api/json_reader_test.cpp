#include "swingfree/api/json_reader.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "expect_input_error.hpp"

namespace swingfree::api {
namespace {

using nlohmann::json;

TEST(ParseJsonText, NaNNamesTheFieldLineAndColumn) {
  EXPECT_INPUT_ERROR(parse_json_text("{\"start\": {\"slew\": NaN}}"), "invalid_json",
                     "start.slew", "line 1, column 20");
  EXPECT_INPUT_ERROR(parse_json_text("{\"start\": {\"slew\": NaN}}"), "invalid_json",
                     "start.slew", "NaN and Infinity are not JSON numbers");
  EXPECT_INPUT_ERROR(parse_json_text("{\"a\": [1, -Infinity]}"), "invalid_json", "a[1]",
                     "NaN and Infinity");
}

TEST(ParseJsonText, SyntaxErrorInsideArraysOfObjects) {
  EXPECT_INPUT_ERROR(parse_json_text("{\"a\": [{\"b\": 1}, {\"c\": tru}]}"), "invalid_json",
                     "a[1].c", "invalid literal");
  EXPECT_INPUT_ERROR(parse_json_text("{\"a\": 1,\n \"b\": }"), "invalid_json", "b", "line 2");
  EXPECT_INPUT_ERROR(parse_json_text(""), "invalid_json", "", "unexpected end of input");
}

TEST(ParseJsonText, OverflowingNumberIsInvalid) {
  EXPECT_INPUT_ERROR(parse_json_text("{\"x\": 1e400}"), "invalid_json", "x", "overflow");
}

TEST(JsonNumber, RejectsNonNumbersAndNonFinite) {
  EXPECT_DOUBLE_EQ(json_number(json(2.5), "p"), 2.5);
  EXPECT_DOUBLE_EQ(json_number(json(-3), "p"), -3.0);
  EXPECT_INPUT_ERROR(json_number(json("2.5"), "p"), "wrong_type", "p", "got a string");
  EXPECT_INPUT_ERROR(json_number(json(true), "p"), "wrong_type", "p", "got a boolean");
  EXPECT_INPUT_ERROR(json_number(json(nullptr), "p"), "wrong_type", "p", "got null");
  EXPECT_INPUT_ERROR(json_number(json(std::numeric_limits<double>::quiet_NaN()), "p"),
                     "not_finite", "p", "finite");
  EXPECT_INPUT_ERROR(json_number(json(std::numeric_limits<double>::infinity()), "p"),
                     "not_finite", "p", "finite");
}

TEST(JsonObjectReader, UnknownKeyListsTheKnownOnes) {
  const json two_keys = {{"a", 1}, {"bb", 2}}, array = json::array();
  EXPECT_INPUT_ERROR(JsonObjectReader(two_keys, "root.x", {"a", "b"}), "unknown_field",
                     "root.x.bb", "unknown field 'bb' (known fields: a, b)");
  EXPECT_INPUT_ERROR(JsonObjectReader(array, "x", {"a"}), "wrong_type", "x",
                     "expected an object, got an array");
}

TEST(JsonObjectReader, RequiredAndOptionalFields) {
  const json doc = {{"a", 1.5}, {"s", "text"}};
  const JsonObjectReader r(doc, "", {"a", "b", "s"});
  EXPECT_EQ(r.number("a"), 1.5);
  EXPECT_FALSE(r.number("b").has_value());
  EXPECT_EQ(r.string("s"), "text");
  EXPECT_INPUT_ERROR(r.required_number("b"), "missing_field", "b", "required");
  EXPECT_INPUT_ERROR(r.string("a"), "wrong_type", "a", "expected a string, got a number");
}

TEST(ErrorJson, WireForm) {
  const InputError e("out_of_range", "must be > 0 s, got 0 s", "actuators.slew.tau");
  EXPECT_EQ(error_json(e), json::parse(R"({"error": {"code": "out_of_range",
      "message": "must be > 0 s, got 0 s", "path": "actuators.slew.tau"}})"));
  EXPECT_STREQ(e.what(), "actuators.slew.tau: must be > 0 s, got 0 s");
}

}  // namespace
}  // namespace swingfree::api
