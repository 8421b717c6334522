// Where the web frontend's static files are: the configured folder, else the build tree's copy
// (a build run in place), else the install tree's. Served at / by swingfree-server.
#pragma once

#include <string>

namespace swingfree::server {

// Empty when no folder with an index.html exists.
std::string resolve_web_root(const std::string& configured);

}  // namespace swingfree::server
