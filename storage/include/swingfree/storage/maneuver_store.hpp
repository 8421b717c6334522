// The service's persistent state: the maneuver cache and the job table (schema.hpp). Every
// operation is one short transaction on a pooled connection, safe to call from any thread.
//
// Job lifecycle (the only transitions the store performs):
//
//        create_or_find_active_job          start_job            complete_job
//   (none) ───────────────────────> queued ───────────> running ────────────> done
//                                     │  ^                 │  finish_job
//                    finish_job       │  └─recover_jobs────┤────────────────> failed | cancelled
//                 (cancelled) <───────┘   (crash while      │
//                                          running)         └─ update_progress (stays running)
//
// Invariants:
//  1. At most one queued or running job per key (enforced by a unique partial index).
//  2. A done job's maneuver is in the cache: both are written in one transaction.
//  3. A terminal state (done, failed, cancelled) is never left.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "swingfree/storage/connection_pool.hpp"

namespace swingfree::storage {

enum class JobState { queued, running, done, failed, cancelled };

// The wire and column spelling: "queued", "running", ...
const char* job_state_name(JobState state);
// The state spelled so, or nullopt.
std::optional<JobState> parse_job_state(std::string_view name);
// done, failed or cancelled.
bool is_terminal(JobState state);

struct ManeuverRecord {
  std::string key;             // SHA-256 hex of the canonical request
  std::string request;         // canonical request, JSON text
  std::string result;          // solver result, JSON text
  std::int64_t created_at_ms{0};
  std::string solver_version;
};

// A maneuver without its (large) request and result, for listings.
struct ManeuverSummary {
  std::string key;
  std::int64_t created_at_ms{0};
  std::string solver_version;
};

struct JobRecord {
  std::int64_t id{0};
  std::string key;
  JobState state{JobState::queued};
  double progress{0.0};  // 0..1
  std::int64_t evaluations{0};
  std::int64_t created_at_ms{0};
  std::optional<std::int64_t> started_at_ms;
  std::optional<std::int64_t> finished_at_ms;
  std::string error;    // why it failed or was cancelled; empty otherwise
  std::string request;  // canonical request, JSON text
};

// Result of create_or_find_active_job.
struct JobAdmission {
  JobRecord job;
  bool created{false};  // false: an active job for the key already existed
};

class ManeuverStore {
 public:
  explicit ManeuverStore(ConnectionPool& pool) : pool_(pool) {}

  // --- maneuver cache ---
  std::optional<ManeuverRecord> find_maneuver(const std::string& key);
  // Inserts the maneuver; false (and no change) when its key is already cached.
  bool put_maneuver(const ManeuverRecord& maneuver);
  // Up to limit maneuvers with keys after after_key, in key order (keyset pagination), leaving
  // out those stored under solver version `except_version` (none left out when empty). The
  // query does the leaving out, so the page is full whenever that many rows remain.
  std::vector<ManeuverSummary> list_maneuvers(std::size_t limit, const std::string& after_key,
                                              const std::string& except_version = "");
  std::int64_t count_maneuvers();

  // --- jobs ---
  // The queued or running job for key, or a new queued one, committed before this returns.
  JobAdmission create_or_find_active_job(const std::string& key, const std::string& request,
                                         std::int64_t now_ms);
  std::optional<JobRecord> find_job(std::int64_t id);
  // queued -> running; false when the job is no longer queued (e.g. cancelled meanwhile).
  bool start_job(std::int64_t id, std::int64_t now_ms);
  // Progress of a running job; ignored for any other state.
  void update_progress(std::int64_t id, double progress, std::int64_t evaluations);
  // In one transaction: caches the maneuver (keeping an existing one) and marks the running job
  // done. False when the job was not running (its maneuver is then not written either).
  bool complete_job(std::int64_t id, const ManeuverRecord& maneuver, std::int64_t evaluations,
                    std::int64_t now_ms);
  // queued|running -> failed|cancelled with a reason; false when the job was already terminal.
  bool finish_job(std::int64_t id, JobState state, const std::string& error,
                  std::int64_t now_ms);
  // Start-up recovery: jobs left running by a crashed process are queued again (progress reset).
  // Returns every queued job id, oldest first.
  std::vector<std::int64_t> recover_jobs();
  std::int64_t count_jobs(JobState state);

 private:
  ConnectionPool& pool_;
};

}  // namespace swingfree::storage
