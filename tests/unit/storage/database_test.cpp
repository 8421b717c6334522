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

TEST(Database, AFullDatabaseRefusesTheWriteAndKeepsWhatWasCommitted) {
  TempDbPath path;
  Database db(path.str());
  db.execute("CREATE TABLE t (x TEXT)");
  db.limit_size(64 << 10);
  const std::string row(4000, 'x');
  int committed = 0;
  bool full = false;
  while (!full && committed < 1000) {
    try {
      Transaction tx(db);
      db.query("INSERT INTO t VALUES (?1)").bind(1, row).run();
      tx.commit();
      ++committed;
    } catch (const StorageFull& e) {
      full = true;
      EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
    }
  }
  ASSERT_TRUE(full) << committed << " rows of 4000 bytes fitted in 64 KiB";
  EXPECT_TRUE(db.integrity_problems().empty());
  Query count = db.query("SELECT count(*) FROM t");
  ASSERT_TRUE(count.step());
  EXPECT_EQ(count.int64(0), committed);
  // Room returns: a deleted row's pages take the next one.
  db.execute("DELETE FROM t WHERE rowid = 1");
  db.query("INSERT INTO t VALUES (?1)").bind(1, row).run();
}

TEST(Database, AnotherProgramsDatabaseIsRefusedUntouched) {
  TempDbPath path;
  {
    Database other(path.str());
    other.execute("CREATE TABLE invoices (id INTEGER PRIMARY KEY); INSERT INTO invoices VALUES (1);");
  }
  Database db(path.str());
  try {
    check_database_file(db, path.str());
    FAIL() << "another program's database was accepted";
  } catch (const StorageError& e) {
    EXPECT_EQ(std::string(e.what()), path.str() + " is not a swingfree database: it has tables "
                                                  "(invoices) but no swingfree schema version");
  }
  EXPECT_EQ(db.user_version(), 0);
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
