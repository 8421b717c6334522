// What every fuzz target shares: the input as text, and the one exception a parser may throw
// for bad input. Anything else escaping (another exception, a crash, a sanitizer report) is a
// finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "swingfree/api/input_error.hpp"

namespace swingfree::fuzz {

inline std::string input_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// Runs parse(text); an api::InputError is the expected answer to bad input.
template <class Parse>
int parse_or_refuse(const std::uint8_t* data, std::size_t size, Parse parse) {
  try {
    parse(input_text(data, size));
  } catch (const api::InputError&) {
  }
  return 0;
}

}  // namespace swingfree::fuzz
