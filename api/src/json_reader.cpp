#include "swingfree/api/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "swingfree/api/input_error.hpp"

namespace swingfree::api {

namespace {

using nlohmann::json;

// SAX consumer that only tracks where in the document the parser is, so that a syntax error can
// name the field whose value it was reading.
class PathTracker {
 public:
  bool null() { return value(); }
  bool boolean(bool) { return value(); }
  bool number_integer(json::number_integer_t) { return value(); }
  bool number_unsigned(json::number_unsigned_t) { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) { return value(); }
  bool string(json::string_t&) { return value(); }
  bool binary(json::binary_t&) { return value(); }
  bool start_object(std::size_t) { return open(false); }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(true); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    frames_.back().key = k;
    return true;
  }
  bool parse_error(std::size_t, const std::string& last_token,
                   const nlohmann::detail::exception&) {
    last_token_ = last_token;
    return false;
  }

  const std::string& last_token() const { return last_token_; }

  // Path of the value being parsed when the parser stopped.
  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) p = f.is_array ? json_path(p, f.index) : json_path(p, f.key);
    return p;
  }

 private:
  struct Frame {
    bool is_array{false};
    std::string key;
    std::size_t index{0};
  };

  bool value() {
    if (!frames_.empty() && frames_.back().is_array) ++frames_.back().index;
    return true;
  }
  bool open(bool is_array) {
    frames_.push_back(Frame{is_array, {}, 0});
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }

  std::vector<Frame> frames_;
  std::string last_token_;
};

// nlohmann's message without its "[json.exception.parse_error.101] parse error " prefix: it then
// reads "at line 1, column 7: syntax error ...".
std::string parser_message(const std::string& what) {
  std::string m = what;
  const std::size_t bracket = m.find("] ");
  if (m.rfind("[json.exception.", 0) == 0 && bracket != std::string::npos) m = m.substr(bracket + 2);
  const std::string prefix = "parse error ";
  if (m.rfind(prefix, 0) == 0) m = m.substr(prefix.size());
  return m;
}

// The token the parser stopped in spells NaN or Infinity (which JSON has no literal for).
bool is_non_finite_literal(const std::string& last_token) {
  const std::size_t start = last_token.find_last_of(":,[ \t\r\n");
  std::string word = start == std::string::npos ? last_token : last_token.substr(start + 1);
  if (!word.empty() && (word[0] == '-' || word[0] == '+')) word = word.substr(1);
  return !word.empty() && (word[0] == 'N' || word[0] == 'n' || word[0] == 'I' || word[0] == 'i');
}

}  // namespace

json parse_json_text(std::string_view text) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    // Parse again, only to learn which field the parser was reading.
    PathTracker tracker;
    json::sax_parse(text.begin(), text.end(), &tracker);
    const std::string detail = parser_message(e.what());
    std::string message = (detail.rfind("at ", 0) == 0 ? "invalid JSON " : "invalid JSON: ") + detail;
    if (is_non_finite_literal(tracker.last_token())) {
      message += " (NaN and Infinity are not JSON numbers)";
    }
    throw InputError(error_code::invalid_json, message, tracker.path());
  }
}

std::string json_path(std::string_view parent, std::string_view key) {
  if (parent.empty()) return std::string(key);
  std::string p(parent);
  p += '.';
  p += key;
  return p;
}

std::string json_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

std::string json_type_name(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::binary: return "binary data";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

double json_number(const json& value, const std::string& path) {
  if (!value.is_number()) {
    throw InputError(error_code::wrong_type, "expected a number, got " + json_type_name(value),
                     path);
  }
  const double v = value.get<double>();
  if (!std::isfinite(v)) {
    throw InputError(error_code::not_finite, "expected a finite number, got " + value.dump(),
                     path);
  }
  return v;
}

JsonObjectReader::JsonObjectReader(const json& value, std::string path,
                                   std::initializer_list<std::string_view> allowed_keys)
    : JsonObjectReader(value, std::move(path),
                       std::vector<std::string>(allowed_keys.begin(), allowed_keys.end())) {}

JsonObjectReader::JsonObjectReader(const json& value, std::string path,
                                   const std::vector<std::string>& allowed_keys)
    : value_(value), path_(std::move(path)) {
  if (!value_.is_object()) {
    throw InputError(error_code::wrong_type, "expected an object, got " + json_type_name(value_),
                     path_);
  }
  check_keys(allowed_keys);
}

void JsonObjectReader::check_keys(const std::vector<std::string>& allowed_keys) const {
  for (const auto& item : value_.items()) {
    if (std::find(allowed_keys.begin(), allowed_keys.end(), item.key()) != allowed_keys.end()) {
      continue;
    }
    std::string known;
    for (const std::string& k : allowed_keys) known += (known.empty() ? "" : ", ") + k;
    throw InputError(error_code::unknown_field,
                     "unknown field '" + item.key() + "' (known fields: " + known + ")",
                     path_of(item.key()));
  }
}

const json* JsonObjectReader::find(std::string_view key) const {
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

std::optional<double> JsonObjectReader::number(std::string_view key) const {
  const json* v = find(key);
  if (v == nullptr) return std::nullopt;
  return json_number(*v, path_of(key));
}

double JsonObjectReader::required_number(std::string_view key) const {
  const std::optional<double> v = number(key);
  if (!v) throw InputError(error_code::missing_field, "required field is missing", path_of(key));
  return *v;
}

std::optional<std::string> JsonObjectReader::string(std::string_view key) const {
  const json* v = find(key);
  if (v == nullptr) return std::nullopt;
  if (!v->is_string()) {
    throw InputError(error_code::wrong_type, "expected a string, got " + json_type_name(*v),
                     path_of(key));
  }
  return v->get<std::string>();
}

}  // namespace swingfree::api
