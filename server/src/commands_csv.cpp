#include "swingfree/server/commands_csv.hpp"

#include <cstdio>
#include <stdexcept>

namespace swingfree::server {

std::string commands_csv(const nlohmann::json& result) {
  static constexpr const char* kColumns[] = {"t", "slew_rate", "luff_rate", "hoist_rate"};
  const auto commands = result.find("commands");
  if (commands == result.end() || !commands->is_object()) {
    throw std::runtime_error("maneuver result has no 'commands' object");
  }
  const nlohmann::json* columns[4];
  for (int c = 0; c < 4; ++c) {
    const auto it = commands->find(kColumns[c]);
    if (it == commands->end() || !it->is_array() || it->size() != (*commands)["t"].size()) {
      throw std::runtime_error(std::string("maneuver result: commands.") + kColumns[c] +
                               " is not an array as long as commands.t");
    }
    columns[c] = &*it;
  }
  std::string csv = "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n";
  char cell[32];
  for (std::size_t row = 0; row < columns[0]->size(); ++row) {
    for (int c = 0; c < 4; ++c) {
      // %.9g keeps a double's value to ~1e-9 relative, as the run-log writer does.
      std::snprintf(cell, sizeof cell, "%.9g", (*columns[c])[row].get<double>());
      csv += cell;
      csv += c == 3 ? '\n' : ',';
    }
  }
  return csv;
}

}  // namespace swingfree::server
