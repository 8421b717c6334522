#include "swingfree/server/simulation_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/api/start_configuration.hpp"
#include "swingfree/sim/bang_coast_bang.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/simulator.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::server {

namespace {

using nlohmann::json;

constexpr const char* kAxes[] = {"slew", "luff", "hoist"};
constexpr const char* kRateNames[] = {"slew_rate", "luff_rate", "hoist_rate"};
constexpr double kMaxDuration_s = 60.0;
constexpr double kMaxSimulatedDuration_s = 1e5;

// An option in (lo, hi] (or [lo, hi] when closed_lo), else out_of_range naming it.
double option(const api::JsonObjectReader& options, const char* key, double lo, double hi,
              bool closed_lo, double fallback) {
  const double v = options.number(key).value_or(fallback);
  if ((closed_lo ? v >= lo : v > lo) && v <= hi) return v;
  char message[128];
  std::snprintf(message, sizeof message, "must be in %s%g, %g], got %g", closed_lo ? "[" : "(",
                lo, hi, v);
  throw api::InputError(api::error_code::out_of_range, message, options.path_of(key));
}

double quantize(double value, double step) { return std::round(value / step) * step; }

// Validated, then angles quantized to 0.01 deg and the cable length to 1 mm.
json configuration(const json& body, const char* name) {
  const auto it = body.find(name);
  if (it == body.end()) {
    throw api::InputError(api::error_code::missing_field,
                          std::string("missing field '") + name + "'", name);
  }
  const StartConfiguration c = api::start_configuration_from_json(*it, name);
  return {{"slew", quantize(rad_to_deg(c.slew_rad), 0.01)},
          {"luff", quantize(rad_to_deg(c.luff_rad), 0.01)},
          {"hoist", quantize(c.cable_m, 0.001)}};
}

double to_si(int axis, double user_value) {
  return axis == static_cast<int>(Axis::hoist) ? user_value : deg_to_rad(user_value);
}

double to_user(int axis, double si_value) {
  return axis == static_cast<int>(Axis::hoist) ? si_value : rad_to_deg(si_value);
}

// Collects what the result reports and polls for a stop between samples.
class ResultSink : public SampleSink {
 public:
  ResultSink(double maneuver_end_s, double duration_s, const ProgressFn& progress,
             const StopFn& should_stop)
      : maneuver_end_s_(maneuver_end_s),
        duration_s_(duration_s),
        progress_(progress),
        should_stop_(should_stop) {}

  bool on_sample(const Sample& s) override {
    last_ = s;
    const double e = std::hypot(s.swing_tangential_rad, s.swing_radial_rad);
    if (s.t_s > maneuver_end_s_) residual_rad_ = std::max(residual_rad_, e);
    // Polling a clock-reading callback every sample would dominate a cheap step.
    if (++count_ % 256 != 0) return true;
    progress_(duration_s_ > 0 ? s.t_s / duration_s_ : 1.0, 0);
    return !should_stop_();
  }

  double residual_rad() const { return residual_rad_; }
  const Sample& last() const { return last_; }

 private:
  double maneuver_end_s_, duration_s_;
  const ProgressFn& progress_;
  const StopFn& should_stop_;
  Sample last_{};
  double residual_rad_{0.0};
  long count_{0};
};

}  // namespace

std::string SimulationSolver::version() const { return "simulate-bcb-1"; }

json SimulationSolver::canonicalize(const json& body) const {
  const api::JsonObjectReader request(body, "", {"start", "end", "model", "options"});
  json canonical = {{"start", configuration(body, "start")}, {"end", configuration(body, "end")}};
  if (canonical["start"] == canonical["end"]) {
    throw api::InputError(api::error_code::out_of_range,
                          "start and end are the same configuration", "end");
  }
  const json* model_json = request.find("model");
  const CraneModel model = api::model_from_json(model_json ? *model_json : json("paper-servo"),
                                                "model");
  canonical["model"] = api::model_to_json(model);

  const json empty = json::object();
  const json* options_json = request.find("options");
  const api::JsonObjectReader options(options_json ? *options_json : empty, "options",
                                      {"max_duration", "sample_hz", "simulated_duration"});
  const double tf = option(options, "max_duration", 0, kMaxDuration_s, false, 5.0);
  const double hz = option(options, "sample_hz", 1, 1000, true, 100.0);
  // Default: the maneuver plus four pendulum periods, the seed paper's residual window.
  const double window_s =
      tf + 4 * pendulum_period_s(model.geometry, canonical["start"]["hoist"].get<double>());
  const double duration =
      option(options, "simulated_duration", tf, kMaxSimulatedDuration_s, true, window_s);
  canonical["options"] = {{"max_duration", tf}, {"sample_hz", hz}, {"simulated_duration", duration}};
  return canonical;
}

json SimulationSolver::solve(const json& request, const ProgressFn& progress,
                             const StopFn& should_stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const CraneModel model = api::model_from_json(request["model"], "model");
  const json& options = request["options"];
  const double tf = options["max_duration"].get<double>();
  const double hz = options["sample_hz"].get<double>();
  const StartConfiguration start = api::start_configuration_from_json(request["start"], "start");
  const double pulse_s = std::min(pendulum_period_s(model.geometry, start.cable_m), tf / 2);

  JointCommands commands;
  json basis = json::object();
  for (int a = 0; a < kAxisCount; ++a) {
    const double distance = request["end"][kAxes[a]].get<double>() -
                            request["start"][kAxes[a]].get<double>();
    if (distance == 0.0) continue;
    const BangCoastBang bcb{pulse_s, pulse_s, tf, to_si(a, distance)};
    commands.axis[a] = bcb.to_rate_profile();
    basis[kAxes[a]] = {{"tp1", pulse_s}, {"tp2", pulse_s}, {"tf", tf}, {"dist", distance}};
  }

  SimulationOptions sim;
  sim.duration_s = options["simulated_duration"].get<double>();
  sim.sample_hz = hz;
  ResultSink sink(tf, sim.duration_s, progress, should_stop);
  const SimulationStatus status = simulate(model, commands, start, sim, sink);

  json cmd = {{"sample_hz", hz}, {"t", json::array()}};
  for (const char* n : kRateNames) cmd[n] = json::array();
  const long samples = std::lround(tf * hz);
  for (long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) / hz;
    cmd["t"].push_back(t);
    for (int a = 0; a < kAxisCount; ++a) {
      cmd[kRateNames[a]].push_back(to_user(a, commands.axis[a].rate_at(t)));
    }
  }

  const Sample& last = sink.last();
  const char* stop_reason = status == SimulationStatus::completed ? "completed"
                            : status == SimulationStatus::stopped ? "stopped"
                                                                  : "diverged";
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return {{"request", request},
          {"duration", tf},
          {"basis", basis},
          {"predicted",
           {{"residual_amplitude_deg", rad_to_deg(sink.residual_rad())},
            {"final",
             {{"t", last.t_s},
              {"slew", rad_to_deg(last.joint[0])},
              {"luff", rad_to_deg(last.joint[1])},
              {"hoist", last.joint[2]}}}}},
          {"commands", cmd},
          {"solver",
           {{"version", version()},
            {"algorithm", "fixed bang-coast-bang, one pendulum period per pulse (not optimized)"},
            {"stop_reason", stop_reason},
            {"evaluations", 1},
            {"wall_time_s", wall_s}}}};
}

}  // namespace swingfree::server
