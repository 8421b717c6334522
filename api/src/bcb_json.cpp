#include "swingfree/api/bcb_json.hpp"

#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::api {

BangCoastBang bcb_from_json(const nlohmann::json& value, Axis axis, const std::string& path) {
  const JsonObjectReader reader(value, path, {"tp1", "tp2", "tf", "dist"});
  BangCoastBang bcb;
  bcb.tp1_s = reader.required_number("tp1");
  bcb.tp2_s = reader.required_number("tp2");
  bcb.tf_s = reader.required_number("tf");
  const double dist = reader.required_number("dist");
  bcb.distance = axis == Axis::hoist ? dist : deg_to_rad(dist);

  detail::check_range(bcb.tp1_s, detail::Range::non_negative(), reader.path_of("tp1"), "s");
  detail::check_range(bcb.tp2_s, detail::Range::non_negative(), reader.path_of("tp2"), "s");
  detail::check_range(bcb.tf_s, detail::Range::positive(), reader.path_of("tf"), "s");
  if (bcb.coast_s() < 0.0) {
    throw InputError(error_code::out_of_range,
                     "tp1 + tp2 = " + detail::format_number(bcb.tp1_s + bcb.tp2_s) +
                         " s exceeds tf = " + detail::format_number(bcb.tf_s) +
                         " s: the coast would be negative",
                     reader.path_of("tp2"));
  }
  return bcb;
}

JointCommands bcb_commands_from_json(const nlohmann::json& value, const std::string& path) {
  const JsonObjectReader reader(value, path, {"slew", "luff", "hoist"});
  JointCommands commands;
  for (Axis axis : {Axis::slew, Axis::luff, Axis::hoist}) {
    if (const nlohmann::json* sub = reader.find(axis_name(axis))) {
      commands.of(axis) = bcb_from_json(*sub, axis, reader.path_of(axis_name(axis))).to_rate_profile();
    }
  }
  return commands;
}

JointCommands bcb_commands_from_text(std::string_view json_text) {
  return bcb_commands_from_json(parse_json_text(json_text));
}

}  // namespace swingfree::api
