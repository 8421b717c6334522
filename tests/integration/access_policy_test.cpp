// The token file and the token comparison behind --token-file (the HTTP behaviour is
// access_scenarios.sh's).
#include "swingfree/server/access_policy.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "swingfree/server/server_config.hpp"

namespace swingfree::server {
namespace {

// A token file with `text` in the test's temporary folder.
std::string token_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "access_policy_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string load_error(const std::string& path) {
  try {
    load_tokens(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(AccessPolicy, TokenFileHoldsOneTokenPerLineTrimmed) {
  const std::string path =
      token_file("tokens", "first-token\n\n  second token \t\r\n\t\nthird\r\n   \n");
  EXPECT_EQ(load_tokens(path), (std::vector<std::string>{"first-token", "second token", "third"}));
  std::remove(path.c_str());
}

TEST(AccessPolicy, TokenFileWithoutTokensOrUnreadableIsRefused) {
  const std::string blank = token_file("blank", " \n\t\r\n\n");
  EXPECT_NE(load_error(blank).find("holds no token"), std::string::npos) << load_error(blank);
  std::remove(blank.c_str());
  const std::string missing = ::testing::TempDir() + "access_policy_missing";
  EXPECT_NE(load_error(missing).find("cannot read"), std::string::npos) << load_error(missing);
}

TEST(AccessPolicy, TokensMatchOnlyWhenEqual) {
  EXPECT_TRUE(constant_time_equals("s3cret-token", "s3cret-token"));
  EXPECT_TRUE(constant_time_equals("", ""));
  EXPECT_FALSE(constant_time_equals("s3cret-token", "s3cret-tokeN"));  // last byte
  EXPECT_FALSE(constant_time_equals("s3cret-token", "S3cret-token"));  // first byte
  EXPECT_FALSE(constant_time_equals("s3cret-token", "s3cret-token-and-more"));  // a prefix
  EXPECT_FALSE(constant_time_equals("s3cret-token-and-more", "s3cret-token"));
  EXPECT_FALSE(constant_time_equals("", "s3cret-token"));
  // A shorter string padded with NUL bytes is not the longer one.
  EXPECT_FALSE(constant_time_equals(std::string("ab\0", 3), "ab"));
  // Bytes that differ only in the high bit.
  EXPECT_FALSE(constant_time_equals("\x80", std::string(1, '\0')));
}

}  // namespace
}  // namespace swingfree::server
