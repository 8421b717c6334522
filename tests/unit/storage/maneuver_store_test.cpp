#include "swingfree/storage/maneuver_store.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "temp_db_path.hpp"

namespace swingfree::storage {
namespace {

ManeuverRecord maneuver(const std::string& key, const std::string& result = "{\"r\":1}") {
  return {key, "{\"q\":1}", result, 1000, "test-1"};
}

class Store : public ::testing::Test {
 protected:
  ConnectionPool pool_{":memory:", 1};
  ManeuverStore store_{pool_};
};

TEST_F(Store, PutAndFindManeuverKeepsTheFirstCopy) {
  EXPECT_FALSE(store_.find_maneuver("a").has_value());
  EXPECT_TRUE(store_.put_maneuver(maneuver("a", "{\"first\":true}")));
  EXPECT_FALSE(store_.put_maneuver(maneuver("a", "{\"second\":true}")));
  const auto found = store_.find_maneuver("a");
  ASSERT_TRUE(found.has_value());
  EXPECT_EQ(found->result, "{\"first\":true}");
  EXPECT_EQ(found->request, "{\"q\":1}");
  EXPECT_EQ(found->created_at_ms, 1000);
  EXPECT_EQ(found->solver_version, "test-1");
  EXPECT_EQ(store_.count_maneuvers(), 1);
}

TEST_F(Store, ListsManeuversInKeyPagesWithoutGapsOrRepeats) {
  for (const char* k : {"d", "a", "e", "b", "c"}) store_.put_maneuver(maneuver(k));
  std::string seen, cursor;
  for (int page = 0; page < 5; ++page) {
    const auto rows = store_.list_maneuvers(2, cursor);
    if (rows.empty()) break;
    for (const auto& r : rows) seen += r.key;
    cursor = rows.back().key;
  }
  EXPECT_EQ(seen, "abcde");
}

// Results of another kind (diagnoses, under their own solver version) interleaved with the
// maneuvers: the query leaves them out, so every page but the last is full and the pages list
// each maneuver once.
TEST_F(Store, ListingLeavesOutAVersionInTheQuery) {
  for (const char* k : {"a", "b", "c", "d", "e", "f", "g", "h", "i", "j"}) {
    ManeuverRecord r = maneuver(k);
    // b, c, d, g, h, i are the other kind: runs of three between the maneuvers.
    if (std::string("bcdghi").find(k[0]) != std::string::npos) r.solver_version = "other-1";
    store_.put_maneuver(r);
  }
  std::vector<std::string> pages;
  std::string cursor;
  for (int page = 0; page < 10; ++page) {
    const auto rows = store_.list_maneuvers(2, cursor, "other-1");
    if (rows.empty()) break;
    std::string keys;
    for (const auto& r : rows) {
      EXPECT_EQ(r.solver_version, "test-1");
      keys += r.key;
    }
    pages.push_back(keys);
    cursor = rows.back().key;
  }
  EXPECT_EQ(pages, (std::vector<std::string>{"ae", "fj"}));
  // Without a version to leave out, every row is listed.
  EXPECT_EQ(store_.list_maneuvers(20, "").size(), 10u);
}

TEST_F(Store, OneActiveJobPerKey) {
  const auto first = store_.create_or_find_active_job("k", "{}", 10);
  EXPECT_TRUE(first.created);
  EXPECT_EQ(first.job.state, JobState::queued);
  EXPECT_EQ(first.job.created_at_ms, 10);
  const auto again = store_.create_or_find_active_job("k", "{}", 20);
  EXPECT_FALSE(again.created);
  EXPECT_EQ(again.job.id, first.job.id);
  ASSERT_TRUE(store_.start_job(first.job.id, 30));
  EXPECT_EQ(store_.create_or_find_active_job("k", "{}", 40).job.id, first.job.id);
  // Once the job has ended, the key may get a new one.
  ASSERT_TRUE(store_.finish_job(first.job.id, JobState::failed, "timeout", 50));
  const auto next = store_.create_or_find_active_job("k", "{}", 60);
  EXPECT_TRUE(next.created);
  EXPECT_NE(next.job.id, first.job.id);
}

TEST_F(Store, CompletingAJobCachesItsManeuverAtomically) {
  const auto job = store_.create_or_find_active_job("k", "{\"q\":1}", 1).job;
  // Not running yet: nothing is written.
  EXPECT_FALSE(store_.complete_job(job.id, maneuver("k"), 5, 2));
  EXPECT_FALSE(store_.find_maneuver("k").has_value());
  ASSERT_TRUE(store_.start_job(job.id, 3));
  store_.update_progress(job.id, 0.5, 7);
  EXPECT_DOUBLE_EQ(store_.find_job(job.id)->progress, 0.5);
  ASSERT_TRUE(store_.complete_job(job.id, maneuver("k"), 42, 4));
  const auto done = store_.find_job(job.id);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->state, JobState::done);
  EXPECT_DOUBLE_EQ(done->progress, 1.0);
  EXPECT_EQ(done->evaluations, 42);
  EXPECT_EQ(done->started_at_ms, 3);
  EXPECT_EQ(done->finished_at_ms, 4);
  EXPECT_TRUE(store_.find_maneuver("k").has_value());
}

TEST_F(Store, TerminalStatesAreFinal) {
  const auto job = store_.create_or_find_active_job("k", "{}", 1).job;
  ASSERT_TRUE(store_.finish_job(job.id, JobState::cancelled, "cancelled by client", 2));
  EXPECT_FALSE(store_.start_job(job.id, 3));
  EXPECT_FALSE(store_.finish_job(job.id, JobState::failed, "late", 4));
  store_.update_progress(job.id, 0.9, 1);
  const auto j = store_.find_job(job.id);
  EXPECT_EQ(j->state, JobState::cancelled);
  EXPECT_EQ(j->error, "cancelled by client");
  EXPECT_DOUBLE_EQ(j->progress, 0.0);
  EXPECT_THROW(store_.finish_job(job.id, JobState::done, "", 5), StorageError);
}

TEST_F(Store, ProgressIsClampedToTheUnitInterval) {
  const auto job = store_.create_or_find_active_job("k", "{}", 1).job;
  store_.start_job(job.id, 2);
  store_.update_progress(job.id, 1.7, 3);
  EXPECT_DOUBLE_EQ(store_.find_job(job.id)->progress, 1.0);
}

TEST(StoreFile, RecoveryRequeuesInterruptedJobsAcrossRestarts) {
  TempDbPath path;
  std::int64_t queued_id = 0, running_id = 0, done_id = 0;
  {
    ConnectionPool pool(path.str(), 2);
    ManeuverStore store(pool);
    done_id = store.create_or_find_active_job("a", "{}", 1).job.id;
    store.start_job(done_id, 2);
    store.complete_job(done_id, maneuver("a"), 1, 3);
    running_id = store.create_or_find_active_job("b", "{}", 4).job.id;
    store.start_job(running_id, 5);
    store.update_progress(running_id, 0.4, 9);
    queued_id = store.create_or_find_active_job("c", "{}", 6).job.id;
  }  // the "process" ends with b running
  ConnectionPool pool(path.str(), 2);
  ManeuverStore store(pool);
  EXPECT_EQ(store.recover_jobs(), (std::vector<std::int64_t>{running_id, queued_id}));
  const auto b = store.find_job(running_id);
  EXPECT_EQ(b->state, JobState::queued);
  EXPECT_DOUBLE_EQ(b->progress, 0.0);
  EXPECT_EQ(b->evaluations, 0);
  EXPECT_FALSE(b->started_at_ms.has_value());
  EXPECT_EQ(store.find_job(done_id)->state, JobState::done);
  EXPECT_TRUE(store.find_maneuver("a").has_value());
}

TEST(StoreFile, ConcurrentAdmissionsOfOneKeyCreateOneJob) {
  TempDbPath path;
  ConnectionPool pool(path.str(), 4);
  ManeuverStore store(pool);
  std::atomic<int> created{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) {
    threads.emplace_back([&] {
      // Separate pools model separate processes sharing the file.
      ConnectionPool own(path.str(), 1);
      ManeuverStore s(own);
      for (int n = 0; n < 10; ++n) {
        if (s.create_or_find_active_job("same", "{}", n).created) ++created;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(created.load(), 1);
  EXPECT_EQ(store.count_jobs(JobState::queued), 1);
}

TEST(JobStateNames, RoundTrip) {
  for (JobState s : {JobState::queued, JobState::running, JobState::done, JobState::failed,
                     JobState::cancelled}) {
    EXPECT_EQ(parse_job_state(job_state_name(s)), s);
  }
  EXPECT_FALSE(parse_job_state("paused").has_value());
  EXPECT_TRUE(is_terminal(JobState::cancelled));
  EXPECT_FALSE(is_terminal(JobState::running));
}

}  // namespace
}  // namespace swingfree::storage
