// Where an HTTP/1.1 request ends, read from the bytes buffered so far, before any worker thread
// sees it: the end of its headers, its Content-Length, and whether it is refused outright
// (request line or headers too long, body too large, no length given). Only the framing is read
// here; cpp-httplib parses the request itself.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace swingfree::server {

struct FramingLimits {
  std::size_t max_request_line_bytes{8192};  // method, URL and version
  std::size_t max_header_bytes{16384};       // request line and headers, CRLFs included
  std::size_t max_body_bytes{4 << 20};
};

struct Framing {
  enum class State {
    incomplete,  // the headers have not all arrived
    framed,      // header_bytes and body_bytes are known
    refused,     // answer status/code/message and close the connection
  };
  State state{State::incomplete};
  std::size_t header_bytes{0};  // request line and headers up to and including the blank line
  std::size_t body_bytes{0};    // Content-Length, 0 without one
  bool expects_continue{false};  // "Expect: 100-continue"
  int status{0};
  std::string code;
  std::string message;
};

// Frames the request at the start of buffered.
Framing frame_request(std::string_view buffered, const FramingLimits& limits);

// The request's bytes with its Expect header line removed (the front has answered it already);
// header_bytes is the framed header length.
std::string without_expect_header(std::string_view request, std::size_t header_bytes);

}  // namespace swingfree::server
