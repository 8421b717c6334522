// The database schema and its migrations. PRAGMA user_version holds the version of the schema a
// file is at; migrate() applies the missing steps in order, each in its own transaction, so a
// crash mid-upgrade leaves the file at the previous version.
//
// Tables (timestamps are Unix milliseconds, UTC):
//   maneuvers(key PRIMARY KEY, request, result, created_at, solver_version)
//     key = SHA-256 (hex) of the canonical request; request and result are JSON text.
//   jobs(id PRIMARY KEY, key, state, progress, evaluations, created_at, started_at, finished_at,
//        error, request)
//     state is one of queued|running|done|failed|cancelled; at most one queued or running job
//     per key (a partial unique index), which makes single-flight hold across processes too.
#pragma once

#include <string>

#include "swingfree/storage/database.hpp"

namespace swingfree::storage {

// The schema version this build writes.
int current_schema_version();

// Brings the database to current_schema_version(). Throws StorageError for a file written by a
// newer build (its version is higher than ours): reading it could misinterpret its tables.
void migrate(Database& db);

// For a file this process only reads (a seed database, a shard to merge): throws StorageError
// naming `path` unless its schema is exactly current_schema_version(). Such a file is never
// migrated, so an older or newer layout is refused rather than misread.
void require_current_schema(Database& db, const std::string& path);

// Refuses, before anything is written, a file that is no swingfree database: one SQLite cannot
// read, one that fails SQLite's quick check (corrupt), and an SQLite database of another program
// (tables but no swingfree schema version). The message names path and the reason.
void check_database_file(Database& db, const std::string& path);

}  // namespace swingfree::storage
