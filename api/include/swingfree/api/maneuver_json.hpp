// Maneuver request JSON <-> swingfree::ManeuverRequest, the wire format of `swingfree optimize`
// and of the service (format and defaults: docs/cli.md, "Request JSON"). User units at the edge
// (deg, m, s, %):
//   {"start": {"slew": deg, "luff": deg, "hoist": m}, "end": {...},
//    "model": "paper-servo" | {model JSON}, "objective": "residual" | "min_time",
//    "options": {"saturation": "allowed" | "avoid", "max_duration": s | null,
//                "basis": "bang_coast_bang" | "shaped_step" | null,
//                "residual_tolerance_pct": %, "position_tolerance_deg": deg,
//                "cable_tolerance_m": m, "robust_cable_length": [lo_m, hi_m] | null,
//                "sample_hz": Hz}}
// start and end are required; everything else is optional and defaults to the core's
// ManeuverRequest defaults (model "paper-servo").
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::api {

// Longest max_duration a request may ask for, s: bounds the work one request can cause.
inline constexpr double kMaxManeuverDuration_s = kMaxTimeHorizon_s;

// The canonical request of a JSON body: every field checked (unknown keys, types, ranges; model
// errors under "model."), start and end quantized to 0.01 deg and 1 mm, every number of the
// model and the options rounded to 12 significant digits, then the core's validate(). Throws
// InputError with the field's path: the reader's codes, or out_of_range / invalid_value for what
// validate() finds (the first problem; the message lists the fields of the others).
// parse_maneuver_request(maneuver_request_to_json(r)) == r for every r it returns, so the request
// optimized is exactly the one its canonical JSON names.
ManeuverRequest parse_maneuver_request(const nlohmann::json& body);

// parse_maneuver_request of JSON text (invalid text -> InputError invalid_json).
ManeuverRequest parse_maneuver_request_text(std::string_view json_text);

// The canonical JSON of a request: every option written (robust_cable_length null when unset),
// the model fully resolved by model_to_json, start/end quantized, numbers at 12 significant
// digits. Two requests with the same physics dump byte-identically, any change of a parameter
// changes the dump: its dump() is the service's cache key material.
nlohmann::json maneuver_request_to_json(const ManeuverRequest& request);

}  // namespace swingfree::api
