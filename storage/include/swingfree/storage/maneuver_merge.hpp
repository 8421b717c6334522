// Union of maneuver databases (shards computed on different machines) into one. Maneuvers are
// content-addressed and deterministic, so two files holding one key must hold the same bytes:
// a key with different request or result text is a conflict, reported and never resolved by
// picking a side. Only the maneuver cache is merged; job tables describe one process's queue.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "swingfree/storage/database.hpp"

namespace swingfree::storage {

struct MergeCounts {
  std::int64_t rows{0};       // maneuvers read from the source
  std::int64_t added{0};      // new to the target, inserted
  std::int64_t identical{0};  // already in the target with the same bytes
  std::vector<std::string> conflict_keys;  // in the target with different bytes; target kept
};

// Copies the source's maneuvers into the target, in key order. The caller holds a transaction
// on the target, so a failed or conflicting merge can be rolled back whole. on_rows is called
// every `progress_every` rows read with the running count.
MergeCounts merge_maneuvers(Database& source, Database& target,
                            const std::function<void(std::int64_t rows)>& on_rows,
                            std::int64_t progress_every = 10000);

}  // namespace swingfree::storage
