#include "cli_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "swingfree/api/model_json.hpp"

namespace swingfree::cli {

namespace code = api::error_code;

std::string read_text_file(const std::string& file, const std::string& option) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw api::InputError(code::io_error, "cannot open '" + file + "' for reading", option);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw api::InputError(code::io_error, "cannot read '" + file + "'", option);
  return text.str();
}

void write_output(const std::string& file, const std::string& option,
                  const std::function<void(std::ostream&)>& write) {
  if (file == "-") {
    write(std::cout);
    std::cout.flush();
    if (!std::cout) throw api::InputError(code::io_error, "cannot write to stdout", option);
    return;
  }
  const std::string temp = file + ".partial-" + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw api::InputError(code::io_error,
                            "cannot create '" + file + "' (is its directory there and writable?)",
                            option);
    }
    try {
      write(out);
    } catch (...) {
      out.close();
      std::remove(temp.c_str());
      throw;
    }
    out.close();
    if (!out) {
      std::remove(temp.c_str());
      throw api::InputError(code::io_error, "cannot write '" + temp + "'", option);
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw api::InputError(code::io_error, "cannot rename '" + temp + "' to '" + file +
                                              "': " + ec.message(),
                          option);
  }
}

CraneModel load_model(const std::string& preset_or_file, const std::string& option) {
  const std::vector<std::string> presets = api::preset_names();
  if (std::find(presets.begin(), presets.end(), preset_or_file) != presets.end()) {
    return api::preset_model(preset_or_file);
  }
  std::ifstream probe(preset_or_file);
  if (!probe) {
    std::string list;
    for (const std::string& p : presets) list += (list.empty() ? "" : ", ") + p;
    throw api::InputError(code::invalid_value,
                          "'" + preset_or_file + "' is neither a preset (" + list +
                              ") nor a readable model JSON file",
                          option);
  }
  const std::string text = read_text_file(preset_or_file, option);
  return with_source(preset_or_file, [&] { return api::model_from_text(text); });
}

}  // namespace swingfree::cli
