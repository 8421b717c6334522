#include "swingfree/storage/maneuver_store.hpp"

#include <array>
#include <utility>

namespace swingfree::storage {

namespace {

constexpr std::array<std::pair<JobState, const char*>, 5> kStateNames = {{
    {JobState::queued, "queued"},
    {JobState::running, "running"},
    {JobState::done, "done"},
    {JobState::failed, "failed"},
    {JobState::cancelled, "cancelled"},
}};

constexpr const char* kJobColumns =
    "id, key, state, progress, evaluations, created_at, started_at, finished_at, error, request";

JobRecord read_job(const Query& q) {
  JobRecord job;
  job.id = q.int64(0);
  job.key = q.text(1);
  // The CHECK constraint admits only known names.
  job.state = parse_job_state(q.text(2)).value_or(JobState::failed);
  job.progress = q.real(3);
  job.evaluations = q.int64(4);
  job.created_at_ms = q.int64(5);
  job.started_at_ms = q.optional_int64(6);
  job.finished_at_ms = q.optional_int64(7);
  job.error = q.text(8);
  job.request = q.text(9);
  return job;
}

std::optional<JobRecord> select_active_job(Database& db, const std::string& key) {
  Query q = db.query(std::string("SELECT ") + kJobColumns +
                     " FROM jobs WHERE key = ?1 AND state IN ('queued', 'running')");
  q.bind(1, key);
  if (!q.step()) return std::nullopt;
  return read_job(q);
}

bool insert_maneuver(Database& db, const ManeuverRecord& m) {
  Query q = db.query(
      "INSERT INTO maneuvers (key, request, result, created_at, solver_version) "
      "VALUES (?1, ?2, ?3, ?4, ?5) ON CONFLICT(key) DO NOTHING");
  q.bind(1, m.key).bind(2, m.request).bind(3, m.result).bind(4, m.created_at_ms);
  q.bind(5, m.solver_version).run();
  return db.changes() == 1;
}

std::int64_t count(Database& db, const std::string& sql, std::string_view value) {
  Query q = db.query(sql);
  if (!value.empty()) q.bind(1, value);
  q.step();
  return q.int64(0);
}

}  // namespace

const char* job_state_name(JobState state) {
  for (const auto& [s, name] : kStateNames) {
    if (s == state) return name;
  }
  return "failed";
}

std::optional<JobState> parse_job_state(std::string_view name) {
  for (const auto& [s, n] : kStateNames) {
    if (name == n) return s;
  }
  return std::nullopt;
}

bool is_terminal(JobState state) {
  return state == JobState::done || state == JobState::failed || state == JobState::cancelled;
}

std::optional<ManeuverRecord> ManeuverStore::find_maneuver(const std::string& key) {
  auto db = pool_.acquire();
  Query q = db->query(
      "SELECT key, request, result, created_at, solver_version FROM maneuvers WHERE key = ?1");
  q.bind(1, key);
  if (!q.step()) return std::nullopt;
  return ManeuverRecord{q.text(0), q.text(1), q.text(2), q.int64(3), q.text(4)};
}

bool ManeuverStore::put_maneuver(const ManeuverRecord& maneuver) {
  auto db = pool_.acquire();
  return insert_maneuver(*db, maneuver);
}

std::vector<ManeuverSummary> ManeuverStore::list_maneuvers(std::size_t limit,
                                                           const std::string& after_key,
                                                           const std::string& except_version) {
  auto db = pool_.acquire();
  Query q = db->query(
      "SELECT key, created_at, solver_version FROM maneuvers "
      "WHERE key > ?1 AND (?3 = '' OR solver_version <> ?3) ORDER BY key LIMIT ?2");
  q.bind(1, after_key).bind(2, static_cast<std::int64_t>(limit)).bind(3, except_version);
  std::vector<ManeuverSummary> out;
  while (q.step()) out.push_back({q.text(0), q.int64(1), q.text(2)});
  return out;
}

std::int64_t ManeuverStore::count_maneuvers() {
  auto db = pool_.acquire();
  return count(*db, "SELECT count(*) FROM maneuvers", {});
}

JobAdmission ManeuverStore::create_or_find_active_job(const std::string& key,
                                                      const std::string& request,
                                                      std::int64_t now_ms) {
  auto db = pool_.acquire();
  Transaction tx(*db);
  if (auto active = select_active_job(*db, key)) {
    return {std::move(*active), false};
  }
  {
    Query q = db->query(
        "INSERT INTO jobs (key, state, created_at, request) VALUES (?1, 'queued', ?2, ?3)");
    q.bind(1, key).bind(2, now_ms).bind(3, request).run();
  }
  JobRecord job;
  job.id = count(*db, "SELECT last_insert_rowid()", {});
  job.key = key;
  job.created_at_ms = now_ms;
  job.request = request;
  tx.commit();
  return {std::move(job), true};
}

std::optional<JobRecord> ManeuverStore::find_job(std::int64_t id) {
  auto db = pool_.acquire();
  Query q = db->query(std::string("SELECT ") + kJobColumns + " FROM jobs WHERE id = ?1");
  q.bind(1, id);
  if (!q.step()) return std::nullopt;
  return read_job(q);
}

bool ManeuverStore::start_job(std::int64_t id, std::int64_t now_ms) {
  auto db = pool_.acquire();
  Query q = db->query(
      "UPDATE jobs SET state = 'running', started_at = ?2 WHERE id = ?1 AND state = 'queued'");
  q.bind(1, id).bind(2, now_ms).run();
  return db->changes() == 1;
}

void ManeuverStore::update_progress(std::int64_t id, double progress, std::int64_t evaluations) {
  auto db = pool_.acquire();
  Query q = db->query(
      "UPDATE jobs SET progress = min(max(?2, 0.0), 1.0), evaluations = ?3 "
      "WHERE id = ?1 AND state = 'running'");
  q.bind(1, id).bind(2, progress).bind(3, evaluations).run();
}

bool ManeuverStore::complete_job(std::int64_t id, const ManeuverRecord& maneuver,
                                 std::int64_t evaluations, std::int64_t now_ms) {
  auto db = pool_.acquire();
  Transaction tx(*db);
  {
    Query q = db->query(
        "UPDATE jobs SET state = 'done', progress = 1.0, evaluations = ?2, finished_at = ?3 "
        "WHERE id = ?1 AND state = 'running'");
    q.bind(1, id).bind(2, evaluations).bind(3, now_ms).run();
  }
  if (db->changes() != 1) return false;
  insert_maneuver(*db, maneuver);
  tx.commit();
  return true;
}

bool ManeuverStore::finish_job(std::int64_t id, JobState state, const std::string& error,
                               std::int64_t now_ms) {
  if (state != JobState::failed && state != JobState::cancelled) {
    throw StorageError(std::string("finish_job: ") + job_state_name(state) +
                       " is not a failure state");
  }
  auto db = pool_.acquire();
  Query q = db->query(
      "UPDATE jobs SET state = ?2, error = ?3, finished_at = ?4 "
      "WHERE id = ?1 AND state IN ('queued', 'running')");
  q.bind(1, id).bind(2, std::string_view(job_state_name(state))).bind(3, error);
  q.bind(4, now_ms).run();
  return db->changes() == 1;
}

std::vector<std::int64_t> ManeuverStore::recover_jobs() {
  auto db = pool_.acquire();
  Transaction tx(*db);
  db->query(
        "UPDATE jobs SET state = 'queued', started_at = NULL, progress = 0, evaluations = 0 "
        "WHERE state = 'running'")
      .run();
  std::vector<std::int64_t> ids;
  {
    Query q = db->query("SELECT id FROM jobs WHERE state = 'queued' ORDER BY id");
    while (q.step()) ids.push_back(q.int64(0));
  }
  tx.commit();
  return ids;
}

std::int64_t ManeuverStore::count_jobs(JobState state) {
  auto db = pool_.acquire();
  return count(*db, "SELECT count(*) FROM jobs WHERE state = ?1", job_state_name(state));
}

}  // namespace swingfree::storage
