// Keeps api/openapi.yaml true: every route the server registers is documented with its method,
// and every documented operation is a route.
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <utility>

#include "swingfree/server/openapi_document.hpp"
#include "swingfree/server/routes.hpp"

namespace swingfree::server {
namespace {

// (METHOD, path) for each operation under `paths:`. The document's layout: two-space indented
// path keys, four-space indented lower-case method keys.
std::set<std::pair<std::string, std::string>> documented_operations() {
  std::set<std::pair<std::string, std::string>> ops;
  std::istringstream in{std::string(openapi_yaml())};
  std::string line, path;
  bool in_paths = false;
  while (std::getline(in, line)) {
    if (line == "paths:") {
      in_paths = true;
      continue;
    }
    if (!in_paths) continue;
    if (!line.empty() && line[0] != ' ') break;  // the next top-level key
    if (line.rfind("  /", 0) == 0 && line.back() == ':') {
      path = line.substr(2, line.size() - 3);
    } else if (line.size() > 5 && line.rfind("    ", 0) == 0 && line[4] != ' ' &&
               line.back() == ':') {
      std::string method = line.substr(4, line.size() - 5);
      for (char& c : method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      ops.insert({method, path});
    }
  }
  return ops;
}

TEST(OpenApi, IsVersion3_1) {
  EXPECT_EQ(std::string(openapi_yaml()).rfind("openapi: 3.1.0\n", 0), 0u);
}

TEST(OpenApi, DocumentsExactlyTheRegisteredRoutes) {
  std::set<std::pair<std::string, std::string>> registered;
  for (const Route& r : routes()) registered.insert({r.method, r.path_template});
  EXPECT_EQ(documented_operations(), registered);
}

}  // namespace
}  // namespace swingfree::server
