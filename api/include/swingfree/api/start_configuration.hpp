// The start configuration of a run in user units (slew and luff in deg, hoist = cable length in
// m), validated and converted to the core's StartConfiguration.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "swingfree/core/simulator.hpp"

namespace swingfree::api {

// Checks every value is finite, luff strictly inside (0, 90) deg and the cable length > 0 m;
// errors name "<path>.slew", "<path>.luff" or "<path>.hoist".
StartConfiguration start_configuration(double slew_deg, double luff_deg, double hoist_m,
                                       const std::string& path = "start");

// The same from a JSON object {"slew": deg, "luff": deg, "hoist": m}, all three required.
StartConfiguration start_configuration_from_json(const nlohmann::json& value,
                                                 const std::string& path = "start");

}  // namespace swingfree::api
