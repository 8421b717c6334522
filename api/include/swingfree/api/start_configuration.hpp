// The start configuration of a run in user units (slew and luff in deg, hoist = cable length in
// m), validated and converted to the core's StartConfiguration; and the check that the commanded
// hoisting keeps a cable to hang from.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::api {

// Checks every value is finite, luff strictly inside (0, 90) deg and the cable length > 0 m;
// errors name "<path>.slew", "<path>.luff" or "<path>.hoist".
StartConfiguration start_configuration(double slew_deg, double luff_deg, double hoist_m,
                                       const std::string& path = "start");

// The same from a JSON object {"slew": deg, "luff": deg, "hoist": m}, all three required.
StartConfiguration start_configuration_from_json(const nlohmann::json& value,
                                                 const std::string& path = "start");

// Checks that the start cable length plus the integral of the hoist command stays > 0 m at all
// times (the commanded cable, as ideal actuators would follow it); else InputError out_of_range
// at `path` saying when and how short it gets.
void check_commanded_cable(const JointCommands& commands, const StartConfiguration& start,
                           const std::string& path);

}  // namespace swingfree::api
