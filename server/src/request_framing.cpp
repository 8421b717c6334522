#include "request_framing.hpp"

#include <algorithm>
#include <cctype>

namespace swingfree::server {

namespace {

constexpr std::string_view kCrlf = "\r\n";
constexpr std::string_view kHeaderEnd = "\r\n\r\n";
// More digits than this cannot be a body length we accept, and cannot overflow.
constexpr std::size_t kMaxLengthDigits = 15;

Framing refused(int status, std::string code, std::string message) {
  Framing f;
  f.state = Framing::State::refused;
  f.status = status;
  f.code = std::move(code);
  f.message = std::move(message);
  return f;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The name and value of one header line; false when it has no colon.
bool split_header(std::string_view line, std::string_view& name, std::string_view& value) {
  const std::size_t colon = line.find(':');
  if (colon == std::string_view::npos) return false;
  // Blanks before the colon are trimmed too: a length must not hide from the framing.
  name = trim(line.substr(0, colon));
  value = trim(line.substr(colon + 1));
  return true;
}

}  // namespace

Framing frame_request(std::string_view buffered, const FramingLimits& limits) {
  const std::size_t line_end = buffered.find(kCrlf);
  const std::size_t line_bytes = line_end == std::string_view::npos ? buffered.size() : line_end;
  if (line_bytes > limits.max_request_line_bytes) {
    return refused(414, "uri_too_long",
                   "request line exceeds " + std::to_string(limits.max_request_line_bytes) +
                       " bytes");
  }
  const std::size_t end = buffered.find(kHeaderEnd);
  const std::size_t header_bytes =
      end == std::string_view::npos ? buffered.size() : end + kHeaderEnd.size();
  if (header_bytes > limits.max_header_bytes) {
    return refused(431, "headers_too_large",
                   "request headers exceed " + std::to_string(limits.max_header_bytes) + " bytes");
  }
  if (end == std::string_view::npos) return {};

  Framing f;
  f.state = Framing::State::framed;
  f.header_bytes = header_bytes;
  bool has_length = false;
  std::string_view rest = buffered.substr(line_end + kCrlf.size(), end - line_end);
  while (!rest.empty()) {
    const std::size_t eol = rest.find(kCrlf);
    const std::string_view line = rest.substr(0, eol);
    rest.remove_prefix(eol == std::string_view::npos ? rest.size() : eol + kCrlf.size());
    std::string_view name, value;
    if (!split_header(line, name, value)) continue;
    if (iequals(name, "Transfer-Encoding")) {
      return refused(411, "length_required",
                     "Transfer-Encoding is not accepted: send the body with a Content-Length");
    }
    if (iequals(name, "Expect") && iequals(value, "100-continue")) f.expects_continue = true;
    if (!iequals(name, "Content-Length")) continue;
    const bool digits = !value.empty() && value.size() <= kMaxLengthDigits &&
                        std::all_of(value.begin(), value.end(), [](char c) {
                          return std::isdigit(static_cast<unsigned char>(c));
                        });
    const std::size_t length = digits ? std::stoull(std::string(value)) : 0;
    if (!digits || (has_length && length != f.body_bytes)) {
      return refused(400, "bad_request", "invalid Content-Length");
    }
    has_length = true;
    f.body_bytes = length;
  }
  if (f.body_bytes > limits.max_body_bytes) {
    return refused(413, "payload_too_large",
                   "request body exceeds " + std::to_string(limits.max_body_bytes) + " bytes");
  }
  return f;
}

std::string without_expect_header(std::string_view request, std::size_t header_bytes) {
  std::string out;
  out.reserve(request.size());
  std::string_view head = request.substr(0, header_bytes);
  while (!head.empty()) {
    const std::size_t eol = head.find(kCrlf);
    const std::size_t len = eol == std::string_view::npos ? head.size() : eol + kCrlf.size();
    std::string_view name, value;
    // out is empty only before the request line, which is never dropped.
    const bool drop = !out.empty() && split_header(head.substr(0, std::min(eol, len)), name, value) &&
                      iequals(name, "Expect");
    if (!drop) out.append(head.substr(0, len));
    head.remove_prefix(len);
  }
  out.append(request.substr(header_bytes));
  return out;
}

}  // namespace swingfree::server
