// The connection front's reading of raw request bytes: framing, and the Expect header removal.
#include "fuzz_input.hpp"
#include "request_framing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using swingfree::server::Framing;
  const std::string bytes = swingfree::fuzz::input_text(data, size);
  const Framing f = swingfree::server::frame_request(bytes, {256, 1024, 4096});
  if (f.state == Framing::State::framed) {
    if (f.header_bytes > bytes.size() || f.body_bytes > 4096) __builtin_trap();
    const std::string stripped = swingfree::server::without_expect_header(bytes, f.header_bytes);
    // Dropping header lines never grows the request nor touches what follows the headers.
    if (stripped.size() > bytes.size() ||
        stripped.compare(stripped.size() - (bytes.size() - f.header_bytes), std::string::npos,
                         bytes, f.header_bytes) != 0) {
      __builtin_trap();
    }
  }
  return 0;
}
