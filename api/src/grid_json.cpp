#include "swingfree/api/grid_json.hpp"

#include <cmath>
#include <string>

#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"

namespace swingfree::api {

namespace {

using nlohmann::json;

constexpr const char* kAxes[] = {"slew", "luff", "hoist"};

// The values of one AXIS entry.
std::vector<double> axis_values(const json& value, const std::string& path) {
  if (value.is_number()) return {json_number(value, path)};
  if (value.is_array()) {
    if (value.empty()) throw InputError(error_code::out_of_range, "must not be empty", path);
    std::vector<double> out;
    for (std::size_t i = 0; i < value.size(); ++i) out.push_back(json_number(value[i], json_path(path, i)));
    return out;
  }
  const JsonObjectReader range(value, path, {"from", "to", "step"});
  const double from = range.required_number("from"), to = range.required_number("to");
  const double step = range.required_number("step");
  if (!(step > 0.0)) {
    throw InputError(error_code::out_of_range, "must be > 0", range.path_of("step"));
  }
  if (to < from) {
    throw InputError(error_code::out_of_range, "must be >= from", range.path_of("to"));
  }
  const double count = std::floor((to - from) / step + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxGridRequests)) {
    throw InputError(error_code::out_of_range,
                     "gives more than " + std::to_string(kMaxGridRequests) + " values",
                     range.path_of("step"));
  }
  std::vector<double> out;
  for (int k = 0; k < static_cast<int>(count); ++k) out.push_back(from + k * step);
  return out;
}

// Every configuration of a "start" or "end" entry.
std::vector<json> configurations(const json& value, const std::string& path) {
  const JsonObjectReader axes(value, path, {"slew", "luff", "hoist"});
  std::vector<json> out{json::object()};
  for (const char* axis : kAxes) {
    const json* entry = axes.find(axis);
    if (!entry) {
      throw InputError(error_code::missing_field, "is required", axes.path_of(axis));
    }
    std::vector<json> next;
    for (const json& partial : out) {
      for (double v : axis_values(*entry, axes.path_of(axis))) {
        json c = partial;
        c[axis] = v;
        next.push_back(std::move(c));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

std::vector<json> expand_grid(const json& grid) {
  const JsonObjectReader top(grid, "", {"start", "end", "model", "objective", "options"});
  for (const char* required : {"start", "end"}) {
    if (!top.find(required)) throw InputError(error_code::missing_field, "is required", required);
  }
  const std::vector<json> starts = configurations(*top.find("start"), "start");
  const std::vector<json> ends = configurations(*top.find("end"), "end");

  std::vector<json> option_sets{json()};
  if (const json* options = top.find("options")) {
    if (options->is_array()) {
      if (options->empty()) throw InputError(error_code::out_of_range, "must not be empty", "options");
      option_sets.assign(options->begin(), options->end());
    } else {
      option_sets = {*options};
    }
  }
  if (static_cast<double>(starts.size()) * static_cast<double>(ends.size()) *
          static_cast<double>(option_sets.size()) >
      static_cast<double>(kMaxGridRequests)) {
    throw InputError(error_code::out_of_range,
                     "the grid has more than " + std::to_string(kMaxGridRequests) + " requests",
                     "");
  }

  std::vector<json> requests;
  for (const json& start : starts) {
    for (const json& end : ends) {
      if (start == end) continue;
      for (const json& options : option_sets) {
        json request = {{"start", start}, {"end", end}};
        if (const json* model = top.find("model")) request["model"] = *model;
        if (const json* objective = top.find("objective")) request["objective"] = *objective;
        if (!options.is_null()) request["options"] = options;
        requests.push_back(std::move(request));
      }
    }
  }
  return requests;
}

}  // namespace swingfree::api
