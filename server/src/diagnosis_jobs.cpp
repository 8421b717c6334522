#include "swingfree/server/diagnosis_jobs.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "swingfree/api/diagnosis_json.hpp"
#include "swingfree/api/diagnosis_runs.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/diagnose/diagnosis.hpp"

namespace swingfree::server {

namespace {

using nlohmann::json;
namespace code = api::error_code;

struct DiagnosisInput {
  CraneModel nominal;
  std::vector<MeasuredRun> runs;
  DiagnosisOptions options;
};

// Reads and checks a diagnosis body (or its canonical inner object: the same fields plus
// "version").
DiagnosisInput read_input(const json& body, bool canonical) {
  const api::JsonObjectReader top(
      body, "",
      canonical ? std::initializer_list<std::string_view>{"version", "model", "runs", "holdout",
                                                          "max_effects"}
                : std::initializer_list<std::string_view>{"model", "runs", "holdout",
                                                          "max_effects"});
  DiagnosisInput in;
  const json* model = top.find("model");
  if (!model) throw api::InputError(code::missing_field, "the nominal model is required", "model");
  in.nominal = api::model_from_json(*model, "model");

  const json* runs = top.find("runs");
  if (!runs || !runs->is_array()) {
    throw api::InputError(runs ? code::wrong_type : code::missing_field,
                          "must be an array of {name, csv} runs", "runs");
  }
  std::vector<std::string> names;
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const std::string path = api::json_path("runs", i);
    const api::JsonObjectReader run((*runs)[i], path, {"name", "csv"});
    const auto name = run.string("name");
    const auto csv = run.string("csv");
    if (!name || name->empty()) {
      throw api::InputError(code::missing_field, "every run needs a name", run.path_of("name"));
    }
    if (!csv) throw api::InputError(code::missing_field, "the run-log CSV text", run.path_of("csv"));
    std::istringstream text(*csv);
    try {
      in.runs.push_back(api::read_measured_run(text, *name));
    } catch (const api::InputError& e) {
      throw api::InputError(e.code, e.message,
                            run.path_of("csv") + (e.path.empty() ? "" : ": " + e.path));
    }
    names.push_back(*name);
  }

  if (const json* holdout = top.find("holdout")) {
    if (!holdout->is_array()) throw api::InputError(code::wrong_type, "must be an array of run names", "holdout");
    for (std::size_t i = 0; i < holdout->size(); ++i) {
      const std::string path = api::json_path("holdout", i);
      if (!(*holdout)[i].is_string()) throw api::InputError(code::wrong_type, "must be a run name", path);
      const std::string name = (*holdout)[i].get<std::string>();
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end()) throw api::InputError(code::invalid_value, "no run named '" + name + "'", path);
      in.options.holdout.push_back(static_cast<std::size_t>(it - names.begin()));
    }
  }
  if (const auto n = top.number("max_effects")) {
    if (*n < 0 || *n > 14 || *n != static_cast<int>(*n)) {
      throw api::InputError(code::out_of_range, "must be an integer in [0, 14]", "max_effects");
    }
    in.options.max_effects = static_cast<int>(*n);
  }
  api::check_diagnosis_input(in.runs, in.options);
  return in;
}

}  // namespace

json canonical_diagnosis_request(const json& body) {
  const DiagnosisInput in = read_input(body, false);
  json inner = {{"version", kDiagnosisVersion},
                {"model", api::model_to_json(in.nominal)},
                {"runs", body.at("runs")},
                {"holdout", body.contains("holdout") ? body.at("holdout") : json::array()},
                {"max_effects", in.options.max_effects}};
  return json{{"diagnosis", std::move(inner)}};
}

bool is_diagnosis_request(const json& canonical) {
  return canonical.is_object() && canonical.size() == 1 && canonical.contains("diagnosis");
}

bool is_diagnosis_request_text(std::string_view canonical_text) {
  // Canonical dumps have sorted keys and a diagnosis has just the one.
  return canonical_text.substr(0, 13) == "{\"diagnosis\":";
}

ServiceSolver::ServiceSolver(std::unique_ptr<ManeuverSolver> maneuvers)
    : maneuvers_(std::move(maneuvers)) {}

std::string ServiceSolver::version() const { return maneuvers_->version(); }

json ServiceSolver::canonicalize(const json& body) const { return maneuvers_->canonicalize(body); }

std::string ServiceSolver::result_version(const json& canonical_request) const {
  return is_diagnosis_request(canonical_request) ? kDiagnosisVersion
                                                 : maneuvers_->result_version(canonical_request);
}

json ServiceSolver::solve(const json& canonical_request, const ProgressFn& progress,
                          const StopFn& should_stop) {
  if (!is_diagnosis_request(canonical_request)) {
    return maneuvers_->solve(canonical_request, progress, should_stop);
  }
  const DiagnosisInput in = read_input(canonical_request.at("diagnosis"), true);
  try {
    const DiagnosisReport report =
        diagnose(in.nominal, in.runs, in.options, [&](const std::string&, double fraction) {
          progress(fraction, 0);
          return !should_stop();
        });
    return api::diagnosis_report_json(report, in.runs);
  } catch (const DiagnosisCancelled&) {
    throw std::runtime_error("diagnosis stopped");
  }
}

}  // namespace swingfree::server
