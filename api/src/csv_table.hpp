// Reading numeric CSV tables with a header line and a time column: the shared part of the command
// and run-log readers. Errors name the line and column ("line 7, column cmd_luff_rate").
#pragma once

#include <istream>
#include <span>
#include <string_view>
#include <vector>

namespace swingfree::api::detail {

// Reads the named columns (in that order) of a CSV whose first line is a header. The columns
// may appear in any order among others, which are ignored; `columns` must contain "t", whose
// values must be non-negative and strictly increasing, except that with `steps` two rows may
// share a time (a command that jumps there). At least one data row is required. Blank
// lines are skipped; cells may carry surrounding spaces. `what` names the file kind in messages
// ("command file"). Throws InputError.
std::vector<std::vector<double>> read_timed_csv(std::istream& in,
                                                std::span<const std::string_view> columns,
                                                std::string_view what, bool steps = false);

}  // namespace swingfree::api::detail
