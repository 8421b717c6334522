// One problem with a request (a maneuver request, a set of measured runs): the field (dotted path
// of the wire format, e.g. "start.luff", "options.max_duration") and a sentence saying why, with
// values in user units.
#pragma once

#include <string>

namespace swingfree {

struct RequestIssue {
  std::string field;
  std::string message;
};

}  // namespace swingfree
