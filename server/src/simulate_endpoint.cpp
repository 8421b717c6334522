#include "swingfree/server/simulate_endpoint.hpp"

#include <cstdio>
#include <sstream>

#include "swingfree/api/bcb_json.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/api/start_configuration.hpp"
#include "swingfree/server/run_columns.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::server {

namespace {

using nlohmann::json;

[[noreturn]] void out_of_range(const std::string& path, const std::string& message) {
  throw api::InputError(api::error_code::out_of_range, message, path);
}

JointCommands commands_of(const api::JsonObjectReader& request) {
  const json* csv = request.find("commands_csv");
  const json* bcb = request.find("bcb");
  if ((csv != nullptr) == (bcb != nullptr)) {
    throw api::InputError(api::error_code::missing_field,
                          "give exactly one of 'commands_csv' and 'bcb'",
                          csv ? "bcb" : "commands_csv");
  }
  if (bcb) return api::bcb_commands_from_json(*bcb, "bcb");
  if (!csv->is_string()) {
    throw api::InputError(api::error_code::wrong_type, "expected CSV text, got " +
                                                           api::json_type_name(*csv),
                          "commands_csv");
  }
  std::istringstream in(csv->get<std::string>());
  try {
    return api::read_command_csv(in);
  } catch (const api::InputError& e) {
    // Say which field the CSV came from; keep the line and column.
    throw api::InputError(e.code, e.message, "commands_csv: " + e.path);
  }
}

}  // namespace

SimulateResponse simulate_endpoint(const json& body, bool csv) {
  const api::JsonObjectReader request(
      body, "", {"model", "start", "commands_csv", "bcb", "duration", "sample_hz"});
  const json* model_json = request.find("model");
  const CraneModel model =
      api::model_from_json(model_json ? *model_json : json("paper-servo"), "model");
  const json* start_json = request.find("start");
  if (!start_json) {
    throw api::InputError(api::error_code::missing_field, "missing field 'start'", "start");
  }
  const StartConfiguration start = api::start_configuration_from_json(*start_json, "start");
  const JointCommands commands = commands_of(request);

  SimulationOptions options;
  options.sample_hz = request.number("sample_hz").value_or(100.0);
  if (!(options.sample_hz >= 1 && options.sample_hz <= 1000)) {
    out_of_range("sample_hz", "must be in [1, 1000] Hz");
  }
  options.duration_s =
      request.number("duration").value_or(default_duration_s(model, commands, start));
  if (!(options.duration_s > 0)) out_of_range("duration", "must be > 0 s");
  if (options.duration_s * options.sample_hz > kMaxSimulateSamples) {
    char message[128];
    std::snprintf(message, sizeof message,
                  "duration x sample_hz must be <= %.0f samples, got %.0f", kMaxSimulateSamples,
                  options.duration_s * options.sample_hz);
    out_of_range("duration", message);
  }

  const RunLog run = simulate_run(model, commands, start, options);
  const char* status = run.status == SimulationStatus::diverged ? "diverged" : "completed";
  if (csv) {
    std::ostringstream out;
    api::write_run_log_csv(out, run.samples);
    return {out.str(), "text/csv"};
  }
  return {json{{"status", status}, {"samples", run.samples.size()}, {"run", run_columns_json(run.samples)}}.dump(),
          "application/json"};
}

}  // namespace swingfree::server
