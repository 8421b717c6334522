#include "swingfree/storage/database.hpp"

#include <sqlite3.h>

#include <algorithm>

namespace swingfree::storage {

namespace {

// The error of SQLite result code rc: StorageFull for a full database, else StorageError.
[[noreturn]] void throw_error(int rc, const std::string& message) {
  if ((rc & 0xff) == SQLITE_FULL) throw StorageFull(message);
  throw StorageError(message);
}

[[noreturn]] void fail(sqlite3* db, std::string_view what) {
  throw_error(sqlite3_errcode(db), "sqlite: " + std::string(what) + ": " + sqlite3_errmsg(db));
}

}  // namespace

Query::~Query() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

void Query::check_bind(int rc) const {
  if (rc != SQLITE_OK) fail(db_, std::string("bind in ") + sqlite3_sql(stmt_));
}

Query& Query::bind(int index, std::string_view text) {
  check_bind(sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()),
                               SQLITE_TRANSIENT));
  return *this;
}

Query& Query::bind(int index, std::int64_t value) {
  check_bind(sqlite3_bind_int64(stmt_, index, value));
  return *this;
}

Query& Query::bind(int index, double value) {
  check_bind(sqlite3_bind_double(stmt_, index, value));
  return *this;
}

Query& Query::bind_null(int index) {
  check_bind(sqlite3_bind_null(stmt_, index));
  return *this;
}

Query& Query::bind(int index, const std::optional<std::int64_t>& value) {
  return value ? bind(index, *value) : bind_null(index);
}

bool Query::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, sqlite3_sql(stmt_));
}

void Query::run() {
  while (step()) {
  }
}

bool Query::is_null(int column) const { return sqlite3_column_type(stmt_, column) == SQLITE_NULL; }

std::int64_t Query::int64(int column) const { return sqlite3_column_int64(stmt_, column); }

double Query::real(int column) const { return sqlite3_column_double(stmt_, column); }

std::string Query::text(int column) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, column));
  return p ? std::string(p, static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
           : std::string();
}

std::optional<std::int64_t> Query::optional_int64(int column) const {
  if (is_null(column)) return std::nullopt;
  return int64(column);
}

Database::Database(const std::string& path, int busy_timeout_ms, OpenMode mode) {
  const int flags = (mode == OpenMode::read_only ? SQLITE_OPEN_READONLY
                                                 : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) |
                    SQLITE_OPEN_NOMUTEX;
  if (sqlite3_open_v2(path.c_str(), &db_, flags, nullptr) != SQLITE_OK) {
    const std::string message = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw StorageError("sqlite: cannot open " + path + ": " + message);
  }
  sqlite3_busy_timeout(db_, busy_timeout_ms);
  if (mode == OpenMode::read_only) return;  // journal settings are the writer's business
  try {
    execute("PRAGMA journal_mode=WAL; PRAGMA synchronous=FULL; PRAGMA foreign_keys=ON;");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

Database::~Database() {
  for (auto& [sql, stmt] : statements_) sqlite3_finalize(stmt);
  sqlite3_close(db_);
}

void Database::execute(const std::string& sql) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    const std::string text = message ? message : "unknown error";
    sqlite3_free(message);
    throw_error(rc, "sqlite: " + sql + ": " + text);
  }
}

void Database::limit_size(std::int64_t max_bytes) {
  Query page = query("PRAGMA page_size");
  page.step();
  const std::int64_t pages = std::max<std::int64_t>(1, max_bytes / page.int64(0));
  // PRAGMA takes no bound parameters; the value is an integer, so formatting it is safe.
  execute("PRAGMA max_page_count=" + std::to_string(pages));
}

Query Database::query(const std::string& sql) {
  auto it = statements_.find(sql);
  if (it == statements_.end()) {
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v3(db_, sql.c_str(), static_cast<int>(sql.size()),
                           SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) != SQLITE_OK) {
      fail(db_, "prepare " + sql);
    }
    it = statements_.emplace(sql, stmt).first;
  }
  return Query(db_, it->second);
}

std::int64_t Database::changes() const { return sqlite3_changes64(db_); }

int Database::user_version() {
  Query q = query("PRAGMA user_version");
  q.step();
  return static_cast<int>(q.int64(0));
}

void Database::set_user_version(int version) {
  // PRAGMA takes no bound parameters; the value is an int, so formatting it is safe.
  execute("PRAGMA user_version=" + std::to_string(version));
}

std::string Database::integrity_problems() {
  // Up to 10 problems: enough to tell a damaged file, short enough for one error message.
  Query q = query("PRAGMA integrity_check(10)");
  std::string problems;
  while (q.step()) {
    const std::string line = q.text(0);
    if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
  }
  return problems;
}

Transaction::Transaction(Database& db) : db_(db) { db_.execute("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
  if (!open_) return;
  try {
    db_.execute("ROLLBACK");
  } catch (const StorageError&) {
    // SQLite already rolled back (e.g. after SQLITE_FULL); nothing left to undo.
  }
}

void Transaction::commit() {
  db_.execute("COMMIT");
  open_ = false;
}

}  // namespace swingfree::storage
