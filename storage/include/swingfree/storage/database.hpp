// A thin RAII layer over one SQLite connection: prepared statements cached per connection,
// parameter binding, row access and transactions. SQLite types never leak out of this header's
// users: sqlite3 appears only as an opaque pointer.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <unordered_map>

struct sqlite3;
struct sqlite3_stmt;

namespace swingfree::storage {

// A failed SQLite call. The message carries SQLite's own message and the statement.
class StorageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The database reached its size limit or its disk is full (SQLITE_FULL). The statement's
// transaction was rolled back, so the file is intact; the same write works once there is room.
class StorageFull : public StorageError {
 public:
  using StorageError::StorageError;
};

// One execution of a cached prepared statement. Binding indices are 1-based (SQLite's), column
// indices 0-based. The destructor resets the statement so the cache can hand it out again.
class Query {
 public:
  Query(sqlite3* db, sqlite3_stmt* stmt) : db_(db), stmt_(stmt) {}
  Query(const Query&) = delete;
  Query& operator=(const Query&) = delete;
  ~Query();

  Query& bind(int index, std::string_view text);
  Query& bind(int index, std::int64_t value);
  Query& bind(int index, double value);
  Query& bind_null(int index);
  // Binds the value or NULL.
  Query& bind(int index, const std::optional<std::int64_t>& value);

  // Advances to the next row: true while a row is available, false when done.
  bool step();
  // Runs a statement that returns no rows.
  void run();

  bool is_null(int column) const;
  std::int64_t int64(int column) const;
  double real(int column) const;
  std::string text(int column) const;
  std::optional<std::int64_t> optional_int64(int column) const;

 private:
  void check_bind(int rc) const;
  sqlite3* db_;
  sqlite3_stmt* stmt_;
};

// How a connection opens its file: read_write creates a missing file; read_only never writes (a
// database shipped from elsewhere, a shard being merged) and fails for a missing file.
enum class OpenMode { read_write, read_only };

// How long a connection waits for another connection's or process' lock before failing.
inline constexpr int kBusyTimeout_ms = 5000;

// One connection. Opening it read-write sets WAL journaling, synchronous=FULL (a commit that returned is on
// disk, so an acknowledged job survives a crash or power loss), foreign keys and a busy timeout,
// so concurrent writers from other connections or processes wait instead of failing.
class Database {
 public:
  // path may be ":memory:" for a private in-memory database.
  explicit Database(const std::string& path, int busy_timeout_ms = kBusyTimeout_ms,
                    OpenMode mode = OpenMode::read_write);
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;
  ~Database();

  // Runs one or more statements that return no rows.
  void execute(const std::string& sql);
  // Caps the file at max_bytes (SQLite's max_page_count, this connection only); past it a write
  // throws StorageFull.
  void limit_size(std::int64_t max_bytes);
  // The statement, prepared once per connection and reused.
  Query query(const std::string& sql);
  // Rows changed by the last INSERT, UPDATE or DELETE on this connection.
  std::int64_t changes() const;
  // The user_version pragma: the schema version stored in the file.
  int user_version();
  void set_user_version(int version);
  // PRAGMA integrity_check: empty when the file is sound, else SQLite's first problems.
  std::string integrity_problems();

 private:
  sqlite3* db_{nullptr};
  std::unordered_map<std::string, sqlite3_stmt*> statements_;
};

// BEGIN IMMEDIATE ... COMMIT. Takes the write lock up front (no deadlock between two readers that
// both want to write); rolls back in the destructor unless commit() ran.
class Transaction {
 public:
  explicit Transaction(Database& db);
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  ~Transaction();
  void commit();

 private:
  Database& db_;
  bool open_{true};
};

}  // namespace swingfree::storage
