// Reading JSON input with precise error paths: text -> json (invalid JSON names the line, column
// and the field being parsed), and a reader for one JSON object that rejects unknown keys and
// checks the type and finiteness of every field it hands out. Every error is an InputError.
#pragma once

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace swingfree::api {

// Parses JSON text. Malformed text (including NaN, Infinity and overflowing numbers, which JSON
// does not have) -> InputError invalid_json; its path is the field being parsed, if any.
nlohmann::json parse_json_text(std::string_view text);

// "parent.key", or "key" when parent is empty.
std::string json_path(std::string_view parent, std::string_view key);
// "parent[index]".
std::string json_path(std::string_view parent, std::size_t index);

// The JSON type of a value in words ("a string", "an array", ...), for messages.
std::string json_type_name(const nlohmann::json& value);

// A finite number, else InputError wrong_type (not a number) or not_finite.
double json_number(const nlohmann::json& value, const std::string& path);

// One JSON object with a fixed set of allowed keys.
class JsonObjectReader {
 public:
  // Throws wrong_type unless value is an object, unknown_field naming the first key that is not
  // in allowed_keys (the message lists the allowed ones).
  JsonObjectReader(const nlohmann::json& value, std::string path,
                   std::initializer_list<std::string_view> allowed_keys);
  JsonObjectReader(const nlohmann::json& value, std::string path,
                   const std::vector<std::string>& allowed_keys);
  // The reader refers to the value: it must outlive the reader.
  JsonObjectReader(nlohmann::json&&, std::string, std::initializer_list<std::string_view>) = delete;
  JsonObjectReader(nlohmann::json&&, std::string, const std::vector<std::string>&) = delete;

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const { return json_path(path_, key); }

  // The raw value of a key, or nullptr when absent.
  const nlohmann::json* find(std::string_view key) const;
  // A finite number, or nullopt when absent.
  std::optional<double> number(std::string_view key) const;
  // A finite number; missing_field when absent.
  double required_number(std::string_view key) const;
  // A string, or nullopt when absent.
  std::optional<std::string> string(std::string_view key) const;

 private:
  void check_keys(const std::vector<std::string>& allowed_keys) const;

  const nlohmann::json& value_;
  std::string path_;
};

}  // namespace swingfree::api
