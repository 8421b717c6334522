#include "swingfree/storage/maneuver_merge.hpp"

namespace swingfree::storage {

MergeCounts merge_maneuvers(Database& source, Database& target,
                            const std::function<void(std::int64_t rows)>& on_rows,
                            std::int64_t progress_every) {
  MergeCounts counts;
  Query rows = source.query(
      "SELECT key, request, result, created_at, solver_version FROM maneuvers ORDER BY key");
  while (rows.step()) {
    const std::string key = rows.text(0);
    const std::string request = rows.text(1);
    const std::string result = rows.text(2);
    ++counts.rows;
    if (on_rows && counts.rows % progress_every == 0) on_rows(counts.rows);
    {
      Query existing = target.query("SELECT request, result FROM maneuvers WHERE key = ?1");
      existing.bind(1, key);
      if (existing.step()) {
        if (existing.text(0) == request && existing.text(1) == result) {
          ++counts.identical;
        } else {
          counts.conflict_keys.push_back(key);
        }
        continue;
      }
    }
    Query insert = target.query(
        "INSERT INTO maneuvers (key, request, result, created_at, solver_version) "
        "VALUES (?1, ?2, ?3, ?4, ?5)");
    insert.bind(1, key).bind(2, request).bind(3, result).bind(4, rows.int64(3));
    insert.bind(5, rows.text(4)).run();
    ++counts.added;
  }
  return counts;
}

}  // namespace swingfree::storage
