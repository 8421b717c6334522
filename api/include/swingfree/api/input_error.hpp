// The api layer's one exception type: bad input from a user, a file or a request body, with a
// machine-readable code and the place it was found. Parsers throw it; clients turn it into an
// exit code 2 (CLI) or a 4xx response (server) with `error_json`.
#pragma once

#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

namespace swingfree::api {

// Error codes carried by InputError::code.
namespace error_code {
inline constexpr const char* invalid_json = "invalid_json";    // text is not JSON
inline constexpr const char* unknown_field = "unknown_field";  // a key the format does not know
inline constexpr const char* wrong_type = "wrong_type";        // e.g. a string where a number goes
inline constexpr const char* not_finite = "not_finite";        // NaN or infinity
inline constexpr const char* out_of_range = "out_of_range";    // a number outside its valid range
inline constexpr const char* invalid_value = "invalid_value";  // a string outside its choices
inline constexpr const char* missing_field = "missing_field";  // a required field or column
inline constexpr const char* invalid_csv = "invalid_csv";      // CSV structure (cells, rows, order)
inline constexpr const char* invalid_option = "invalid_option";  // command-line usage
inline constexpr const char* io_error = "io_error";              // a file cannot be read or written
}  // namespace error_code

class InputError : public std::runtime_error {
 public:
  // what() is "path: message", or the message alone when the path is empty.
  // path: where the problem is, e.g. "actuators.slew.km" (JSON, dots between keys, [i] for array
  // elements) or "line 7, column cmd_luff_rate" (CSV); empty for the document as a whole.
  InputError(std::string code, std::string message, std::string path);

  std::string code;
  std::string message;
  std::string path;
};

// The wire form {"error": {"code": ..., "message": ..., "path": ...}}.
nlohmann::json error_json(const InputError& error);

}  // namespace swingfree::api
