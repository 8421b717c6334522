// A small pool of connections to one database file: a thread borrows a connection for one
// operation, so each connection is used by one thread at a time (SQLite's "multi-thread" mode)
// and its prepared statements stay cached between operations.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "swingfree/storage/database.hpp"

namespace swingfree::storage {

class ConnectionPool {
 public:
  // Opens the first connection, checks the file (check_database_file) and migrates the schema,
  // so a bad file fails here, at start-up. ":memory:" is one private database, so it gets
  // exactly one connection. A read_only pool never migrates: the file must already be at the
  // current schema version. max_bytes > 0 caps the file's size on every connection
  // (Database::limit_size).
  ConnectionPool(std::string path, std::size_t max_connections,
                 OpenMode mode = OpenMode::read_write, std::int64_t max_bytes = 0);
  ConnectionPool(const ConnectionPool&) = delete;
  ConnectionPool& operator=(const ConnectionPool&) = delete;

  // A borrowed connection, returned to the pool on destruction.
  class Lease {
   public:
    Lease(ConnectionPool& pool, std::unique_ptr<Database> db)
        : pool_(&pool), db_(std::move(db)) {}
    Lease(Lease&&) = default;
    Lease& operator=(Lease&&) = delete;
    ~Lease();
    Database& operator*() const { return *db_; }
    Database* operator->() const { return db_.get(); }

   private:
    ConnectionPool* pool_;
    std::unique_ptr<Database> db_;
  };

  // Blocks while every connection is borrowed and the pool is at its limit.
  Lease acquire();

  const std::string& path() const { return path_; }

 private:
  void release(std::unique_ptr<Database> db);
  std::unique_ptr<Database> open_connection() const;

  std::string path_;
  std::size_t max_connections_;
  OpenMode mode_;
  std::int64_t max_bytes_;
  std::mutex mutex_;
  std::condition_variable returned_;
  std::vector<std::unique_ptr<Database>> idle_;
  std::size_t open_{0};
};

}  // namespace swingfree::storage
