#include "shard.hpp"

#include <charconv>
#include <cstdint>
#include <stdexcept>

#include "swingfree/api/input_error.hpp"

namespace swingfree::cli {

namespace {

// A whole decimal number filling all of text, or false.
bool parse_whole(const std::string& text, std::size_t* out) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *out);
  return !text.empty() && ec == std::errc() && ptr == end;
}

}  // namespace

Shard parse_shard(const std::string& text, const std::string& option) {
  const std::size_t slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !parse_whole(text.substr(0, slash), &shard.index) ||
      !parse_whole(text.substr(slash + 1), &shard.count)) {
    throw api::InputError(api::error_code::invalid_option,
                          "expected I/N (shard I of N, I counted from 0), got '" + text + "'",
                          option);
  }
  if (shard.count < 1 || shard.count > kMaxShardCount || shard.index >= shard.count) {
    throw api::InputError(api::error_code::out_of_range,
                          "'" + text + "': need 0 <= I < N <= " + std::to_string(kMaxShardCount),
                          option);
  }
  return shard;
}

std::size_t shard_of_key(const std::string& key, std::size_t count) {
  constexpr std::size_t kHexDigits = 15;
  std::uint64_t prefix = 0;
  const char* begin = key.data();
  const char* end = begin + std::min(kHexDigits, key.size());
  const auto [ptr, ec] = std::from_chars(begin, end, prefix, 16);
  if (key.size() < kHexDigits || ec != std::errc() || ptr != end) {
    throw std::invalid_argument("cache key '" + key + "' is not a hex digest");
  }
  return static_cast<std::size_t>(prefix % count);
}

}  // namespace swingfree::cli
