#include "swingfree/api/start_configuration.hpp"

#include <cmath>

#include "number_fields.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/sim/units.hpp"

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

void check_commanded_cable(const JointCommands& commands, const StartConfiguration& start,
                           const std::string& path) {
  const RateProfile& hoist = commands.of(Axis::hoist);
  const std::vector<double>& t = hoist.knot_times_s();
  const std::vector<double>& rate = hoist.knot_rates();
  // The cable is shortest at a knot or where the rate turns from paying in to paying out.
  std::vector<double> candidates = t;
  for (std::size_t k = 0; k + 1 < t.size(); ++k) {
    if (rate[k] < 0.0 && rate[k + 1] > 0.0) {
      candidates.push_back(t[k] + (t[k + 1] - t[k]) * (-rate[k] / (rate[k + 1] - rate[k])));
    }
  }
  double shortest_m = start.cable_m, when_s = 0.0;
  for (double tc : candidates) {
    const double cable_m = start.cable_m + hoist.integral_to(tc);
    if (cable_m < shortest_m) {
      shortest_m = cable_m;
      when_s = tc;
    }
  }
  if (shortest_m > 0.0) return;
  throw InputError(error_code::out_of_range,
                   "the hoist commands shorten the cable from " +
                       detail::format_number(start.cable_m) + " m to " +
                       detail::format_number(shortest_m) + " m at t = " +
                       detail::format_number(when_s) + " s; it must stay > 0 m",
                   path);
}

}  // namespace swingfree::api
