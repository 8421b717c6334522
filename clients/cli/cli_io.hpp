// File input and output of the CLI: whole-file reads, atomic writes ("-" = stdout), the
// `--model` argument (preset name or model JSON file), and naming the source of an input error.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "swingfree/api/input_error.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree::cli {

// The whole file; InputError io_error at `option` when it cannot be read.
std::string read_text_file(const std::string& file, const std::string& option);

// Runs write on a temporary file beside `file` and renames it into place only when everything
// was written, so a failure leaves no partial file. "-" writes to stdout.
void write_output(const std::string& file, const std::string& option,
                  const std::function<void(std::ostream&)>& write);

// A preset name or the path of a model JSON file.
CraneModel load_model(const std::string& preset_or_file, const std::string& option);

// Runs parse and prefixes the path of any InputError with the source it read (a file name), so
// the message names both: "cmd.csv: line 7, column t: ...".
template <class Parse>
auto with_source(const std::string& source, Parse&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const api::InputError& e) {
    throw api::InputError(e.code, e.message, e.path.empty() ? source : source + ": " + e.path);
  }
}

}  // namespace swingfree::cli
