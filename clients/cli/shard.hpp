// The partition of a precompute grid into N shards, for running one grid as N independent jobs
// (Slurm array tasks, Kubernetes indexed pods). A request's shard is a function of its cache key
// alone, so every machine agrees on it without coordination, and every request is in exactly one
// shard whatever the order or duplication of the grid.
#pragma once

#include <cstddef>
#include <string>

namespace swingfree::cli {

struct Shard {
  std::size_t index{0};  // 0-based, < count
  std::size_t count{1};
};

// The largest shard count accepted: far beyond any job array, small enough to stay meaningful.
inline constexpr std::size_t kMaxShardCount = 100000;

// "I/N" with 0 <= I < N <= kMaxShardCount; api::InputError naming `option` otherwise.
Shard parse_shard(const std::string& text, const std::string& option);

// The shard (0..count-1) of a cache key: its first 15 hex digits (60 bits of a SHA-256, so
// uniform) modulo count. Throws std::invalid_argument for a key that is not hex.
std::size_t shard_of_key(const std::string& key, std::size_t count);

}  // namespace swingfree::cli
