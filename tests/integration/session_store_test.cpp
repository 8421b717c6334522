// SessionStore under concurrent use, as the HTTP threads use it: creating, finding, advancing
// (under the session's lock), removing and expiring sessions from several threads at once. Run
// under ThreadSanitizer by scripts/test_sanitizers.sh.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "swingfree/api/model_json.hpp"
#include "swingfree/api/start_configuration.hpp"
#include "swingfree/server/session_store.hpp"

namespace swingfree::server {
namespace {

SessionSpec ideal_spec() {
  SessionSpec spec;
  spec.model = api::preset_model("paper-ideal");
  spec.start = api::start_configuration(10, 45, 1);
  spec.sample_hz = 100;
  spec.model_json = "paper-ideal";
  spec.start_json = {{"slew", 10}, {"luff", 45}, {"hoist", 1}};
  return spec;
}

TEST(SessionStoreConcurrency, ThreadsCreateAdvanceAndRemoveTheirOwnSessions) {
  constexpr int kThreads = 8;
  constexpr int kRounds = 40;
  constexpr std::size_t kSamplesPerAdvance = 5;
  SessionStore store({kThreads * 2, 600.0});
  const SessionSpec spec = ideal_spec();
  std::atomic<int> removed{0};
  std::atomic<int> wrong_history{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int round = 0; round < kRounds; ++round) {
        const std::string id = store.create(spec)->id();
        for (int step = 0; step < 3; ++step) {
          const auto session = store.find(id);
          ASSERT_NE(session, nullptr);
          auto lock = session->lock();
          session->advance({0.01, 0.0, 0.0}, kSamplesPerAdvance);
        }
        {
          const auto session = store.find(id);
          auto lock = session->lock();
          if (session->history().size() != 3 * kSamplesPerAdvance) ++wrong_history;
        }
        if (store.remove(id)) ++removed;
        store.render_metrics();
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(wrong_history.load(), 0);
  EXPECT_EQ(removed.load(), kThreads * kRounds);
  EXPECT_EQ(store.active(), 0u);
}

TEST(SessionStoreConcurrency, ExpiryRacesWithUseWithoutLosingCount) {
  // A clock the test moves: sessions expire while other threads look them up.
  std::atomic<std::int64_t> now_ms{0};
  SessionStore store({1000, 0.05}, [&] {
    return SessionStore::Clock::time_point(std::chrono::milliseconds(now_ms.load()));
  });
  const SessionSpec spec = ideal_spec();
  std::atomic<int> created{0};
  std::atomic<bool> done{false};
  std::thread clock([&] {
    while (!done) {
      now_ms += 10;
      std::this_thread::yield();
    }
  });
  std::vector<std::thread> users;
  for (int t = 0; t < 4; ++t) {
    users.emplace_back([&] {
      for (int i = 0; i < 100; ++i) {
        const auto session = store.create(spec);
        ++created;
        // Found or already expired, never anything in between.
        if (const auto again = store.find(session->id())) {
          EXPECT_EQ(again, session);
        }
        store.active();
      }
    });
  }
  for (auto& u : users) u.join();
  done = true;
  clock.join();
  now_ms += 1000;
  EXPECT_EQ(store.active(), 0u);
  const std::string metrics = store.render_metrics();
  EXPECT_NE(metrics.find("swingfree_sessions_created_total " + std::to_string(created.load()) + "\n"),
            std::string::npos)
      << metrics;
}

}  // namespace
}  // namespace swingfree::server
