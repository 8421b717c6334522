#include "swingfree/server/web_root.hpp"

#include <filesystem>

namespace swingfree::server {

std::string resolve_web_root(const std::string& configured) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto usable = [&ec](const std::string& dir) {
    return !dir.empty() && fs::is_regular_file(fs::path(dir) / "index.html", ec);
  };
  if (!configured.empty()) return usable(configured) ? configured : std::string();
  for (const char* dir : {SWINGFREE_WEB_BUILD_DIR, SWINGFREE_WEB_INSTALL_DIR}) {
    if (usable(dir)) return dir;
  }
  return {};
}

}  // namespace swingfree::server
