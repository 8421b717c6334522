#include "swingfree/api/start_configuration.hpp"

#include <cmath>

#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/core/units.hpp"

namespace swingfree::api {

namespace {

void require_finite(double v, const std::string& path) {
  if (!std::isfinite(v)) {
    throw InputError(error_code::not_finite,
                     "expected a finite number, got " + detail::format_number(v), path);
  }
}

}  // namespace

StartConfiguration start_configuration(double slew_deg, double luff_deg, double hoist_m,
                                       const std::string& path) {
  require_finite(slew_deg, json_path(path, "slew"));
  require_finite(luff_deg, json_path(path, "luff"));
  require_finite(hoist_m, json_path(path, "hoist"));
  // The boom must point above the horizon and below the vertical; the cable must exist.
  detail::check_range(luff_deg, detail::Range::open(0.0, 90.0), json_path(path, "luff"), "deg");
  detail::check_range(hoist_m, detail::Range::positive(), json_path(path, "hoist"), "m");
  return StartConfiguration{deg_to_rad(slew_deg), deg_to_rad(luff_deg), hoist_m};
}

StartConfiguration start_configuration_from_json(const nlohmann::json& value,
                                                 const std::string& path) {
  const JsonObjectReader reader(value, path, {"slew", "luff", "hoist"});
  return start_configuration(reader.required_number("slew"), reader.required_number("luff"),
                             reader.required_number("hoist"), path);
}

}  // namespace swingfree::api
