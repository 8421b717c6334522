#include "swingfree/server/run_columns.hpp"

#include <string>

#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::server {

nlohmann::json run_columns_json(std::span<const Sample> samples) {
  using nlohmann::json;
  json c = json::object();
  for (const auto name : api::kRunLogColumns) c[std::string(name)] = json::array();
  for (const Sample& s : samples) {
    c["t"].push_back(s.t_s);
    c["cmd_slew_rate"].push_back(rad_to_deg(s.cmd_rate[0]));
    c["cmd_luff_rate"].push_back(rad_to_deg(s.cmd_rate[1]));
    c["cmd_hoist_rate"].push_back(s.cmd_rate[2]);
    c["slew"].push_back(rad_to_deg(s.joint[0]));
    c["luff"].push_back(rad_to_deg(s.joint[1]));
    c["hoist"].push_back(s.joint[2]);
    c["swing_tangential"].push_back(rad_to_deg(s.swing_tangential_rad));
    c["swing_radial"].push_back(rad_to_deg(s.swing_radial_rad));
  }
  return c;
}

}  // namespace swingfree::server
