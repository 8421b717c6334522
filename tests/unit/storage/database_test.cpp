#include "swingfree/storage/database.hpp"

#include <gtest/gtest.h>

#include "swingfree/storage/schema.hpp"
#include "temp_db_path.hpp"

namespace swingfree::storage {
namespace {

TEST(Database, FileDatabaseUsesWriteAheadLog) {
  TempDbPath path;
  Database db(path.str());
  Query q = db.query("PRAGMA journal_mode");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "wal");
}

TEST(Database, TransactionRollsBackUnlessCommitted) {
  Database db(":memory:");
  db.execute("CREATE TABLE t (x INTEGER)");
  {
    Transaction tx(db);
    db.query("INSERT INTO t VALUES (1)").run();
  }
  {
    Transaction tx(db);
    db.query("INSERT INTO t VALUES (2)").run();
    tx.commit();
  }
  Query q = db.query("SELECT group_concat(x) FROM t");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.text(0), "2");
}

TEST(Database, CachedStatementIsResetWhenAQueryEndsEarly) {
  Database db(":memory:");
  db.execute("CREATE TABLE t (x INTEGER); INSERT INTO t VALUES (1), (2), (3);");
  const std::string sql = "SELECT x FROM t WHERE x >= ?1 ORDER BY x";
  {
    Query q = db.query(sql);
    q.bind(1, std::int64_t{2});
    ASSERT_TRUE(q.step());
    EXPECT_EQ(q.int64(0), 2);  // abandoned with a row pending
  }
  Query q = db.query(sql);
  q.bind(1, std::int64_t{1});
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 1);
}

TEST(Database, ErrorsNameTheStatementAndSqliteReason) {
  Database db(":memory:");
  try {
    db.query("SELECT * FROM missing_table");
    FAIL() << "expected StorageError";
  } catch (const StorageError& e) {
    EXPECT_STREQ(e.what(), "sqlite: prepare SELECT * FROM missing_table: no such table: "
                           "missing_table");
  }
}

TEST(Schema, MigratesAFreshFileAndIsIdempotent) {
  TempDbPath path;
  {
    Database db(path.str());
    EXPECT_EQ(db.user_version(), 0);
    migrate(db);
    EXPECT_EQ(db.user_version(), current_schema_version());
  }
  Database db(path.str());
  migrate(db);
  EXPECT_EQ(db.user_version(), current_schema_version());
  Query q = db.query("SELECT count(*) FROM sqlite_master WHERE name IN ('maneuvers', 'jobs')");
  ASSERT_TRUE(q.step());
  EXPECT_EQ(q.int64(0), 2);
}

TEST(Schema, RefusesAFileFromANewerBuild) {
  Database db(":memory:");
  db.set_user_version(current_schema_version() + 1);
  try {
    migrate(db);
    FAIL() << "expected StorageError";
  } catch (const StorageError& e) {
    const std::string expected = "database schema version " +
                                 std::to_string(current_schema_version() + 1) +
                                 " is newer than this build supports (" +
                                 std::to_string(current_schema_version()) + ")";
    EXPECT_EQ(e.what(), expected);
  }
}

TEST(Schema, RejectsAnUnknownJobState) {
  Database db(":memory:");
  migrate(db);
  EXPECT_THROW(db.execute("INSERT INTO jobs (key, state, created_at, request) "
                          "VALUES ('k', 'paused', 0, '{}')"),
               StorageError);
}

}  // namespace
}  // namespace swingfree::storage
