#include "swingfree/storage/schema.hpp"

#include <array>
#include <string>

namespace swingfree::storage {

namespace {

// Step i brings a file from version i to version i + 1. Append only; never edit a shipped step.
constexpr std::array<const char*, 1> kMigrations = {
    R"sql(
CREATE TABLE maneuvers (
  key            TEXT PRIMARY KEY NOT NULL,
  request        TEXT NOT NULL,
  result         TEXT NOT NULL,
  created_at     INTEGER NOT NULL,
  solver_version TEXT NOT NULL
);
CREATE TABLE jobs (
  id          INTEGER PRIMARY KEY AUTOINCREMENT,
  key         TEXT NOT NULL,
  state       TEXT NOT NULL
              CHECK (state IN ('queued', 'running', 'done', 'failed', 'cancelled')),
  progress    REAL NOT NULL DEFAULT 0 CHECK (progress >= 0 AND progress <= 1),
  evaluations INTEGER NOT NULL DEFAULT 0,
  created_at  INTEGER NOT NULL,
  started_at  INTEGER,
  finished_at INTEGER,
  error       TEXT,
  request     TEXT NOT NULL
);
CREATE UNIQUE INDEX jobs_one_active_per_key ON jobs(key) WHERE state IN ('queued', 'running');
CREATE INDEX jobs_by_state ON jobs(state, id);
)sql",
};

}  // namespace

int current_schema_version() { return static_cast<int>(kMigrations.size()); }

void migrate(Database& db) {
  for (;;) {
    Transaction tx(db);
    // Read the version inside the write transaction: another process may have just migrated.
    const int version = db.user_version();
    if (version > current_schema_version()) {
      throw StorageError("database schema version " + std::to_string(version) +
                         " is newer than this build supports (" +
                         std::to_string(current_schema_version()) + ")");
    }
    if (version == current_schema_version()) return;
    db.execute(kMigrations[static_cast<std::size_t>(version)]);
    db.set_user_version(version + 1);
    tx.commit();
  }
}

void check_database_file(Database& db, const std::string& path) {
  std::string problems;
  try {
    Query check = db.query("PRAGMA quick_check(10)");
    while (check.step()) {
      if (check.text(0) != "ok") problems += (problems.empty() ? "" : "; ") + check.text(0);
    }
  } catch (const StorageError& e) {
    throw StorageError(path + " is not a readable SQLite database (" + e.what() + ")");
  }
  if (!problems.empty()) throw StorageError(path + " is corrupt: " + problems);
  if (db.user_version() != 0) return;
  std::string tables;
  Query q = db.query(
      "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
      "ORDER BY name");
  while (q.step()) tables += (tables.empty() ? "" : ", ") + q.text(0);
  if (!tables.empty()) {
    throw StorageError(path + " is not a swingfree database: it has tables (" + tables +
                       ") but no swingfree schema version");
  }
}

void require_current_schema(Database& db, const std::string& path) {
  const int version = db.user_version();
  if (version != current_schema_version()) {
    throw StorageError(path + ": database schema version " + std::to_string(version) +
                       ", this build reads only version " +
                       std::to_string(current_schema_version()));
  }
}

}  // namespace swingfree::storage
