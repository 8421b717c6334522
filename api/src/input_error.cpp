#include "swingfree/api/input_error.hpp"

#include <utility>

namespace swingfree::api {

namespace {

std::string join_path_message(const std::string& path, const std::string& message) {
  return path.empty() ? message : path + ": " + message;
}

}  // namespace

InputError::InputError(std::string code_, std::string message_, std::string path_)
    : std::runtime_error(join_path_message(path_, message_)),
      code(std::move(code_)),
      message(std::move(message_)),
      path(std::move(path_)) {}

nlohmann::json error_json(const InputError& error) {
  return {{"error", {{"code", error.code}, {"message", error.message}, {"path", error.path}}}};
}

}  // namespace swingfree::api
