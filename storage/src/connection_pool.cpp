#include "swingfree/storage/connection_pool.hpp"

#include "swingfree/storage/schema.hpp"

namespace swingfree::storage {

ConnectionPool::ConnectionPool(std::string path, std::size_t max_connections, OpenMode mode,
                               std::int64_t max_bytes)
    : path_(std::move(path)),
      max_connections_(path_ == ":memory:" ? 1 : (max_connections == 0 ? 1 : max_connections)),
      mode_(mode),
      max_bytes_(max_bytes) {
  std::unique_ptr<Database> db;
  try {
    db = open_connection();
  } catch (const StorageError& e) {
    // Typically "file is not a database", from the first statement on a file of another kind.
    throw StorageError(path_ + " cannot be opened as a swingfree database: " + e.what());
  }
  check_database_file(*db, path_);
  if (mode_ == OpenMode::read_only) {
    require_current_schema(*db, path_);
  } else {
    migrate(*db);
  }
  idle_.push_back(std::move(db));
  open_ = 1;
}

ConnectionPool::Lease::~Lease() {
  if (db_) pool_->release(std::move(db_));
}

ConnectionPool::Lease ConnectionPool::acquire() {
  std::unique_lock lock(mutex_);
  returned_.wait(lock, [&] { return !idle_.empty() || open_ < max_connections_; });
  if (!idle_.empty()) {
    std::unique_ptr<Database> db = std::move(idle_.back());
    idle_.pop_back();
    return Lease(*this, std::move(db));
  }
  ++open_;
  lock.unlock();
  try {
    return Lease(*this, open_connection());
  } catch (...) {
    lock.lock();
    --open_;
    returned_.notify_one();
    throw;
  }
}

std::unique_ptr<Database> ConnectionPool::open_connection() const {
  auto db = std::make_unique<Database>(path_, kBusyTimeout_ms, mode_);
  if (max_bytes_ > 0) db->limit_size(max_bytes_);
  return db;
}

void ConnectionPool::release(std::unique_ptr<Database> db) {
  {
    std::lock_guard lock(mutex_);
    idle_.push_back(std::move(db));
  }
  returned_.notify_one();
}

}  // namespace swingfree::storage
