// `swingfree merge`: unions maneuver databases (the shards of a precompute run on many machines)
// into one. Every input is checked (a database, this schema version, PRAGMA integrity_check)
// before anything is written; the union is one transaction, so a conflict or an error leaves the
// target as it was; merging a file twice changes nothing.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli_args.hpp"
#include "subcommands.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/storage/database.hpp"
#include "swingfree/storage/maneuver_merge.hpp"
#include "swingfree/storage/schema.hpp"

namespace swingfree::cli {

namespace {

namespace fs = std::filesystem;
using api::InputError;
namespace code = api::error_code;

const CommandSpec& merge_spec() {
  static const CommandSpec spec{
      "merge",
      "Union maneuver databases (shards from 'swingfree precompute --shard') into one.",
      {
          {"into", "DB", "the target database, created if missing", true},
      },
      "Each SHARD.db must be a maneuver database of this build's schema version that passes\n"
      "PRAGMA integrity_check; all are checked before anything is written. A maneuver already\n"
      "in the target with the same bytes is skipped, so merging again changes nothing. A key\n"
      "held with different bytes by two files is a conflict: conflicts are listed (up to 20)\n"
      "and nothing is written. The target is checked again after the merge and left as one\n"
      "self-contained file (rollback journal, no -wal), ready to ship to replicas.\n"
      "Exit codes: 0 merged, 2 bad input or conflicts (the file is named), 1 internal error.\n\n"
      "Example:\n"
      "  swingfree merge --into maneuvers.db out/shard-*-of-8.db\n",
      "SHARD.db"};
  return spec;
}

// Conflicts listed in full up to this many; beyond it, only counted.
constexpr std::size_t kConflictsListed = 20;

// An input opened read-only after its checks: exists, is a database of our schema version, and
// is sound. InputError naming the file otherwise.
std::unique_ptr<storage::Database> open_checked_input(const std::string& path) {
  if (!fs::is_regular_file(path)) {
    throw InputError(code::io_error, "no such database file", path);
  }
  try {
    auto db = std::make_unique<storage::Database>(path, storage::kBusyTimeout_ms,
                                                     storage::OpenMode::read_only);
    storage::require_current_schema(*db, path);
    if (const std::string problems = db->integrity_problems(); !problems.empty()) {
      throw InputError(code::io_error, "integrity check failed: " + problems, path);
    }
    return db;
  } catch (const storage::StorageError& e) {
    throw InputError(code::io_error, std::string("not a usable maneuver database: ") + e.what(),
                     path);
  }
}

// The target: a new file gets the schema; an existing one must be at our version and sound.
std::unique_ptr<storage::Database> open_target(const std::string& path) {
  const bool existed = fs::exists(path);
  try {
    auto db = std::make_unique<storage::Database>(path);
    if (existed) {
      storage::require_current_schema(*db, path);
      if (const std::string problems = db->integrity_problems(); !problems.empty()) {
        throw InputError(code::io_error, "integrity check failed: " + problems, path);
      }
    } else {
      storage::migrate(*db);
    }
    return db;
  } catch (const storage::StorageError& e) {
    throw InputError(code::io_error, std::string("not a usable maneuver database: ") + e.what(),
                     "--into " + path);
  }
}

// Removes a target this run created, with SQLite's side files, after a failed merge.
void remove_created(const std::string& path) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal"}) fs::remove(path + suffix);
}

// Where the target's copy of a conflicting key came from: the first earlier input holding it,
// else the target itself (it had the key before this run).
std::string holder_of(const std::string& key, const std::vector<std::string>& inputs,
                      std::vector<std::unique_ptr<storage::Database>>& sources, std::size_t before,
                      const std::string& target_path) {
  for (std::size_t j = 0; j < before; ++j) {
    storage::Query q = sources[j]->query("SELECT 1 FROM maneuvers WHERE key = ?1");
    q.bind(1, key);
    if (q.step()) return inputs[j];
  }
  return target_path;
}

struct MergeTotals {
  std::int64_t added{0}, identical{0};
  std::size_t conflicts{0};
};

// Every input into the target in one transaction, committed only without conflicts.
MergeTotals merge_all(const std::vector<std::string>& inputs,
                      std::vector<std::unique_ptr<storage::Database>>& sources,
                      storage::Database& target, const std::string& target_path) {
  MergeTotals totals;
  storage::Transaction tx(target);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const storage::MergeCounts counts =
        storage::merge_maneuvers(*sources[i], target, [&](std::int64_t rows) {
          std::fprintf(stderr, "merge: %s: %lld maneuvers read\n", inputs[i].c_str(),
                       static_cast<long long>(rows));
        });
    std::fprintf(stderr,
                 "merge: %s (%zu/%zu): %lld maneuvers, %lld new, %lld identical, %zu conflicts\n",
                 inputs[i].c_str(), i + 1, inputs.size(), static_cast<long long>(counts.rows),
                 static_cast<long long>(counts.added), static_cast<long long>(counts.identical),
                 counts.conflict_keys.size());
    for (const std::string& key : counts.conflict_keys) {
      if (totals.conflicts++ < kConflictsListed) {
        std::fprintf(stderr, "merge: conflict: key %s: different bytes in %s and %s\n",
                     key.c_str(), inputs[i].c_str(),
                     holder_of(key, inputs, sources, i, target_path).c_str());
      }
    }
    totals.added += counts.added;
    totals.identical += counts.identical;
  }
  if (totals.conflicts == 0) tx.commit();
  return totals;
}

// After the commit: one self-contained file (WAL folded in, rollback journal), checked again.
void finish_target(storage::Database& target, const std::string& target_path) {
  target.execute("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode=DELETE;");
  if (const std::string problems = target.integrity_problems(); !problems.empty()) {
    throw storage::StorageError(target_path + ": integrity check after the merge failed: " +
                                problems);
  }
}

}  // namespace

int run_merge(std::span<const std::string> argv) {
  const ParsedArgs args = parse_args(merge_spec(), argv);
  if (args.help_requested()) {
    std::cout << help_text(merge_spec());
    return 0;
  }
  const std::string target_path = *args.get("into");
  const std::vector<std::string>& inputs = args.positional();
  if (inputs.empty()) {
    throw InputError(code::invalid_option, "no SHARD.db to merge (see --help)", "SHARD.db");
  }
  std::vector<std::unique_ptr<storage::Database>> sources;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    sources.push_back(open_checked_input(inputs[i]));
    if (fs::exists(target_path) && fs::equivalent(inputs[i], target_path)) {
      throw InputError(code::invalid_option, "is the --into database itself", inputs[i]);
    }
    std::fprintf(stderr, "merge: checked %s (%zu/%zu)\n", inputs[i].c_str(), i + 1,
                 inputs.size());
  }

  const bool created = !fs::exists(target_path);
  std::unique_ptr<storage::Database> target = open_target(target_path);
  const MergeTotals totals = merge_all(inputs, sources, *target, target_path);
  if (totals.conflicts > 0) {
    target.reset();
    if (created) remove_created(target_path);
    throw InputError(code::invalid_value,
                     std::to_string(totals.conflicts) +
                         " keys with different bytes in two files (listed above); nothing written",
                     "SHARD.db");
  }
  finish_target(*target, target_path);
  storage::Query count = target->query("SELECT count(*) FROM maneuvers");
  count.step();
  std::fprintf(stderr, "merge: %s holds %lld maneuvers (%lld added, %lld already present)\n",
               target_path.c_str(), static_cast<long long>(count.int64(0)),
               static_cast<long long>(totals.added), static_cast<long long>(totals.identical));
  return 0;
}

}  // namespace swingfree::cli
