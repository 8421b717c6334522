#include "swingfree/storage/maneuver_merge.hpp"

#include <gtest/gtest.h>

#include "swingfree/storage/connection_pool.hpp"
#include "swingfree/storage/maneuver_store.hpp"
#include "swingfree/storage/schema.hpp"
#include "temp_db_path.hpp"

namespace swingfree::storage {
namespace {

// A migrated database file holding the given (key, result) maneuvers.
void fill(const std::string& path, const std::vector<std::pair<std::string, std::string>>& rows) {
  ConnectionPool pool(path, 1);
  ManeuverStore store(pool);
  for (const auto& [key, result] : rows) store.put_maneuver({key, "{}", result, 1, "v1"});
}

// A second file next to a TempDbPath (whose name is per test), removed with its WAL files.
struct SiblingPath {
  explicit SiblingPath(const TempDbPath& base) : path(base.str() + ".source.db") {}
  ~SiblingPath() {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
  }
  std::string path;
};

TEST(MergeManeuvers, AddsNewSkipsIdenticalAndReportsConflicts) {
  TempDbPath target_path;
  SiblingPath source_path(target_path);
  fill(source_path.path, {{"a", "1"}, {"b", "2"}, {"c", "3"}});
  fill(target_path.str(), {{"b", "2"}, {"c", "other"}});
  Database source(source_path.path, kBusyTimeout_ms, OpenMode::read_only);
  Database target(target_path.str());
  Transaction tx(target);
  std::vector<std::int64_t> calls;
  const MergeCounts counts =
      merge_maneuvers(source, target, [&](std::int64_t rows) { calls.push_back(rows); }, 2);
  tx.commit();
  EXPECT_EQ(counts.rows, 3);
  EXPECT_EQ(counts.added, 1);
  EXPECT_EQ(counts.identical, 1);
  EXPECT_EQ(counts.conflict_keys, std::vector<std::string>{"c"});
  EXPECT_EQ(calls, std::vector<std::int64_t>{2});
  Query q = target.query("SELECT group_concat(key || '=' || result, ',') FROM "
                         "(SELECT key, result FROM maneuvers ORDER BY key)");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "a=1,b=2,c=other");  // the conflict keeps the target's bytes
}

TEST(ReadOnlyDatabase, CannotWrite) {
  TempDbPath path;
  fill(path.str(), {{"a", "1"}});
  Database db(path.str(), kBusyTimeout_ms, OpenMode::read_only);
  EXPECT_THROW(db.execute("DELETE FROM maneuvers"), StorageError);
  EXPECT_TRUE(db.integrity_problems().empty());
}

TEST(ReadOnlyDatabase, MissingFileIsRefused) {
  TempDbPath path;
  EXPECT_THROW(Database(path.str() + ".missing", kBusyTimeout_ms, OpenMode::read_only), StorageError);
}

TEST(ReadOnlyPool, RefusesAnotherSchemaVersion) {
  TempDbPath path;
  fill(path.str(), {});
  Database(path.str()).set_user_version(current_schema_version() + 1);
  try {
    ConnectionPool pool(path.str(), 2, OpenMode::read_only);
    FAIL() << "opened a file of another schema version";
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find(path.str()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swingfree::storage
