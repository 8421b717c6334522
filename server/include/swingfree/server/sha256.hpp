// SHA-256 (FIPS 180-4) of a byte string, for cache keys. Implemented here rather than taken from
// OpenSSL: libcpp-httplib links libcrypto, but only as its own private dependency, and a cache key
// needs none of OpenSSL's machinery.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace swingfree::server {

using Sha256Digest = std::array<std::uint8_t, 32>;

Sha256Digest sha256(std::string_view data);

// The digest as 64 lower-case hex digits.
std::string sha256_hex(std::string_view data);

}  // namespace swingfree::server
