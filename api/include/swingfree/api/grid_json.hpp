// The grid of a precompute run (`swingfree precompute --grid grid.json`): ranges of start and
// end configurations crossed with option sets, expanded into optimization request bodies (the
// wire format of docs/optimizer.md). Format (docs/cli.md):
//   {"start": {"slew": AXIS, "luff": AXIS, "hoist": AXIS},
//    "end":   {"slew": AXIS, "luff": AXIS, "hoist": AXIS},
//    "model": ..., "objective": ..., "options": {...} | [{...}, ...]}
// where AXIS is a number, a list of numbers, or {"from": a, "to": b, "step": s} (inclusive).
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace swingfree::api {

// More requests than this in one grid is a typo in a step, not a job to start.
inline constexpr std::size_t kMaxGridRequests = 100000;

// Every request of the grid, in a fixed order (start slew, luff, hoist, end slew, luff, hoist,
// options). Pairs whose start equals their end are left out. Throws InputError naming the field.
// The requests themselves are validated later, by the solver's canonicalization.
std::vector<nlohmann::json> expand_grid(const nlohmann::json& grid);

}  // namespace swingfree::api
