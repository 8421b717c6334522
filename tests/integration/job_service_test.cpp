// The job service in-process, with a solver whose run is under the test's control.
#include "swingfree/server/job_service.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <thread>

namespace swingfree::server {
namespace {

using storage::JobState;
using namespace std::chrono_literals;

// Runs until released, stopped, or (with fail set) throws. Counts its solves.
class GateSolver : public ManeuverSolver {
 public:
  std::string version() const override { return "gate-1"; }
  nlohmann::json canonicalize(const nlohmann::json& body) const override { return body; }
  nlohmann::json solve(const nlohmann::json& request, const ProgressFn& progress,
                       const StopFn& should_stop) override {
    ++solves;
    ++running;
    while (!released && !should_stop()) {
      progress(0.5, 3);
      std::this_thread::sleep_for(1ms);
    }
    --running;
    if (fail) throw std::runtime_error("boom");
    return {{"request", request}, {"solver", {{"evaluations", 17}}}};
  }

  std::atomic<int> solves{0}, running{0};
  std::atomic<bool> released{false}, fail{false};
};

void wait_until(const std::function<bool()>& condition) {
  for (int i = 0; i < 5000 && !condition(); ++i) std::this_thread::sleep_for(1ms);
  ASSERT_TRUE(condition());
}

class JobServiceTest : public ::testing::Test {
 protected:
  void start(JobServiceOptions options) {
    service_ = std::make_unique<JobService>(store_, solver_, metrics_, options);
    service_->start();
  }
  storage::ConnectionPool pool_{":memory:", 1};
  storage::ManeuverStore store_{pool_};
  GateSolver solver_;
  Metrics metrics_;
  std::unique_ptr<JobService> service_;
};

TEST_F(JobServiceTest, IdenticalConcurrentSubmissionsShareOneJob) {
  start({2, 64, 60});
  std::vector<std::thread> clients;
  std::vector<std::int64_t> ids(20);
  for (int i = 0; i < 20; ++i) {
    clients.emplace_back([&, i] { ids[i] = service_->submit("k", "{}").job.id; });
  }
  for (auto& c : clients) c.join();
  for (const auto id : ids) EXPECT_EQ(id, ids[0]);
  solver_.released = true;
  const auto done = service_->wait(ids[0], 5s);
  ASSERT_TRUE(done.has_value());
  EXPECT_EQ(done->state, JobState::done);
  EXPECT_EQ(done->evaluations, 17);
  EXPECT_EQ(solver_.solves.load(), 1);
  EXPECT_TRUE(store_.find_maneuver("k").has_value());
}

TEST_F(JobServiceTest, FullQueueRefusesNewKeysButJoinsExistingOnes) {
  start({1, 1, 60});
  const auto a = service_->submit("a", "{}").job.id;
  wait_until([&] { return solver_.running == 1; });  // a runs, the queue is empty
  service_->submit("b", "{}");                       // b waits: the queue is full
  EXPECT_THROW(service_->submit("c", "{}"), QueueFull);
  EXPECT_TRUE(service_->submit("b", "{}").joined);
  EXPECT_EQ(service_->queue_depth(), 1u);
  solver_.released = true;
  EXPECT_EQ(service_->wait(a, 5s)->state, JobState::done);
}

TEST_F(JobServiceTest, CancelsQueuedAndRunningJobs) {
  start({1, 64, 60});
  const auto running = service_->submit("a", "{}").job.id;
  const auto queued = service_->submit("b", "{}").job.id;
  wait_until([&] { return solver_.running == 1; });
  const Cancellation q = service_->cancel(queued);
  EXPECT_TRUE(q.was_active);
  EXPECT_EQ(q.job->state, JobState::cancelled);
  const Cancellation r = service_->cancel(running);
  EXPECT_EQ(r.job->state, JobState::cancelled);
  EXPECT_EQ(r.job->error, "cancelled by client");
  EXPECT_FALSE(store_.find_maneuver("a").has_value());
  EXPECT_FALSE(service_->cancel(running).was_active);
  EXPECT_FALSE(service_->cancel(999).job.has_value());
  EXPECT_EQ(solver_.solves.load(), 1);  // b never ran
}

TEST_F(JobServiceTest, TimeLimitFailsTheJobWithTheReason) {
  start({1, 64, 0.05});
  const auto id = service_->submit("a", "{}").job.id;
  const auto job = service_->wait(id, 5s);
  EXPECT_EQ(job->state, JobState::failed);
  EXPECT_EQ(job->error, "job exceeded its time limit of 0.05 s");
}

TEST_F(JobServiceTest, SolverExceptionFailsTheJob) {
  solver_.fail = true;
  solver_.released = true;
  start({1, 64, 60});
  const auto job = service_->wait(service_->submit("a", "{}").job.id, 5s);
  EXPECT_EQ(job->state, JobState::failed);
  EXPECT_EQ(job->error, "solver failed: boom");
}

TEST(JobServiceRestart, AJobRunningAtShutdownIsResumedByTheNextStart) {
  const auto path = std::filesystem::temp_directory_path() / "swingfree_job_restart.db";
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
  std::int64_t id = 0;
  {
    storage::ConnectionPool pool(path.string(), 2);
    storage::ManeuverStore store(pool);
    GateSolver solver;
    Metrics metrics;
    JobService service(store, solver, metrics, {1, 64, 60});
    service.start();
    id = service.submit("k", "{}").job.id;
    wait_until([&] { return solver.running == 1; });
    service.stop();
    EXPECT_EQ(store.find_job(id)->state, JobState::running);
  }
  storage::ConnectionPool pool(path.string(), 2);
  storage::ManeuverStore store(pool);
  GateSolver solver;
  solver.released = true;
  Metrics metrics;
  JobService service(store, solver, metrics, {1, 64, 60});
  service.start();
  EXPECT_EQ(service.wait(id, 5s)->state, JobState::done);
  EXPECT_TRUE(store.find_maneuver("k").has_value());
  service.stop();
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
}

}  // namespace
}  // namespace swingfree::server
