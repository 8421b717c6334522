// api/openapi.yaml, embedded into the binary at build time (server/CMakeLists.txt generates the
// definition), so the served document is always the one the build was made from.
#pragma once

#include <string_view>

namespace swingfree::server {

std::string_view openapi_yaml();

}  // namespace swingfree::server
