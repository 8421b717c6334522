#include "swingfree/server/server_config.hpp"

#include <gtest/gtest.h>

#include <map>

namespace swingfree::server {
namespace {

const std::vector<std::string> kSolvers = {"optimize", "simulate"};

std::optional<ServerConfig> parse(const std::vector<std::string>& args,
                                  const std::map<std::string, std::string>& env = {}) {
  return parse_server_config(
      args,
      [&](const std::string& name) -> std::optional<std::string> {
        const auto it = env.find(name);
        return it == env.end() ? std::nullopt : std::optional<std::string>(it->second);
      },
      kSolvers);
}

std::string error_of(const std::vector<std::string>& args,
                     const std::map<std::string, std::string>& env = {}) {
  try {
    parse(args, env);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ServerConfig, DefaultsWithTheFirstSolver) {
  const auto c = parse({});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->host, "127.0.0.1");
  EXPECT_EQ(c->port, 8080);
  EXPECT_EQ(c->db_path, "data/swingfree.db");
  EXPECT_EQ(c->queue_limit, 64u);
  EXPECT_EQ(c->solver, "optimize");
}

TEST(ServerConfig, LiveSessionLimitsAndWebRoot) {
  const auto defaults = parse({});
  EXPECT_EQ(defaults->max_sessions, 64u);
  EXPECT_EQ(defaults->session_idle_timeout_s, 600.0);
  EXPECT_EQ(defaults->web_root, "");
  const auto c = parse({"--max-sessions", "3", "--session-idle-timeout=1.5", "--web-root", "w"},
                       {{"SWINGFREE_MAX_SESSIONS", "7"}});
  EXPECT_EQ(c->max_sessions, 3u);
  EXPECT_EQ(c->session_idle_timeout_s, 1.5);
  EXPECT_EQ(c->web_root, "w");
  EXPECT_EQ(error_of({"--max-sessions", "0"}), "--max-sessions: '0' is not an integer in [1, 10000]");
  EXPECT_EQ(error_of({"--session-idle-timeout", "-1"}),
            "--session-idle-timeout: '-1' is not a positive number of seconds");
}

TEST(ServerConfig, CommandLineOverridesEnvironment) {
  const auto c = parse({"--port", "9000", "--job-timeout=2.5", "--solver", "simulate"},
                       {{"SWINGFREE_PORT", "7000"}, {"SWINGFREE_WORKERS", "3"},
                        {"SWINGFREE_DB", "/tmp/x.db"}, {"SWINGFREE_QUEUE_LIMIT", "5"}});
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->port, 9000);
  EXPECT_EQ(c->workers, 3u);
  EXPECT_EQ(c->db_path, "/tmp/x.db");
  EXPECT_EQ(c->queue_limit, 5u);
  EXPECT_DOUBLE_EQ(c->job_timeout_s, 2.5);
  EXPECT_EQ(c->solver, "simulate");
}

TEST(ServerConfig, HelpReturnsNothing) { EXPECT_FALSE(parse({"--port", "1", "--help"})); }

TEST(ServerConfig, BadValuesNameTheirSource) {
  EXPECT_EQ(error_of({"--port", "http"}), "--port: 'http' is not an integer in [0, 65535]");
  EXPECT_EQ(error_of({"--port=70000"}), "--port: '70000' is not an integer in [0, 65535]");
  EXPECT_EQ(error_of({}, {{"SWINGFREE_WORKERS", "0"}}),
            "SWINGFREE_WORKERS: '0' is not an integer in [1, 256]");
  EXPECT_EQ(error_of({"--job-timeout", "-1"}),
            "--job-timeout: '-1' is not a positive number of seconds");
  EXPECT_EQ(error_of({"--job-timeout", "nan"}),
            "--job-timeout: 'nan' is not a positive number of seconds");
  EXPECT_EQ(error_of({"--solver", "magic"}),
            "--solver: unknown solver 'magic' (known: optimize, simulate)");
  EXPECT_EQ(error_of({"--verbose"}), "unknown option '--verbose' (see --help)");
  EXPECT_EQ(error_of({"--db"}), "--db: missing value");
}

}  // namespace
}  // namespace swingfree::server
