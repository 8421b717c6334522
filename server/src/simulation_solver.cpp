#include "swingfree/server/simulation_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <initializer_list>

#include "swingfree/core/bang_coast_bang.hpp"
#include "swingfree/core/payload.hpp"
#include "swingfree/core/simulator.hpp"
#include "swingfree/core/units.hpp"

namespace swingfree::server {

namespace {

using nlohmann::json;

constexpr const char* kPresets[] = {"paper-servo", "paper-ideal"};
constexpr const char* kAxes[] = {"slew", "luff", "hoist"};
constexpr double kMaxSimulatedDuration_s = 1e5;

std::string join(const std::string& path, const std::string& field) {
  return path.empty() ? field : path + "." + field;
}

// Rejects fields outside `allowed`, naming the first unknown one.
void check_fields(const json& object, const std::string& path,
                  std::initializer_list<const char*> allowed) {
  for (const auto& [name, value] : object.items()) {
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; })) {
      throw RequestError("unknown_field", "unknown field '" + name + "'", join(path, name));
    }
  }
}

const json& require_object(const json& parent, const std::string& path, const char* name) {
  const auto it = parent.find(name);
  if (it == parent.end()) {
    throw RequestError("missing_field", std::string("missing field '") + name + "'",
                       join(path, name));
  }
  if (!it->is_object()) {
    throw RequestError("wrong_type", std::string("'") + name + "' must be an object",
                       join(path, name));
  }
  return *it;
}

// A finite number in [lo, hi] (open at an end where open_lo/open_hi), or fallback when absent.
double number_field(const json& parent, const std::string& path, const char* name, double lo,
                    double hi, bool open_lo, bool open_hi, const double* fallback) {
  const std::string field_path = join(path, name);
  const auto it = parent.find(name);
  if (it == parent.end()) {
    if (fallback) return *fallback;
    throw RequestError("missing_field", std::string("missing field '") + name + "'", field_path);
  }
  if (!it->is_number()) {
    throw RequestError("wrong_type", std::string("'") + name + "' must be a number", field_path);
  }
  const double v = it->get<double>();
  const bool below = open_lo ? !(v > lo) : !(v >= lo);
  const bool above = open_hi ? !(v < hi) : !(v <= hi);
  if (!std::isfinite(v) || below || above) {
    char range[64];
    std::snprintf(range, sizeof range, "%s%g, %g%s", open_lo ? "(" : "[", lo, hi,
                  open_hi ? ")" : "]");
    throw RequestError("out_of_range",
                       std::string("'") + name + "' must be finite and in " + range, field_path);
  }
  return v;
}

double quantize(double value, double step) { return std::round(value / step) * step; }

// start/end: angles quantized to 0.01 deg, cable length to 1 mm.
json configuration(const json& body, const char* name) {
  const json& c = require_object(body, "", name);
  check_fields(c, name, {"slew", "luff", "hoist"});
  return {{"slew", quantize(number_field(c, name, "slew", -720, 720, false, false, nullptr), 0.01)},
          {"luff", quantize(number_field(c, name, "luff", 0, 90, true, true, nullptr), 0.01)},
          {"hoist", quantize(number_field(c, name, "hoist", 0, 100, true, false, nullptr), 0.001)}};
}

CraneModel preset(const std::string& name) {
  return name == "paper-ideal" ? paper_ideal_model() : paper_servo_model();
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
  if (!body.is_object()) throw RequestError("wrong_type", "the request must be an object", "");
  check_fields(body, "", {"start", "end", "model", "options"});
  json canonical = {{"start", configuration(body, "start")}, {"end", configuration(body, "end")}};
  if (canonical["start"] == canonical["end"]) {
    throw RequestError("out_of_range", "start and end are the same configuration", "end");
  }

  std::string model = "paper-servo";
  if (const auto it = body.find("model"); it != body.end()) {
    const bool known = it->is_string() && std::any_of(std::begin(kPresets), std::end(kPresets),
                                                      [&](const char* p) { return *it == p; });
    if (!known) {
      throw RequestError(it->is_string() ? "out_of_range" : "wrong_type",
                         "'model' must be one of \"paper-servo\", \"paper-ideal\"", "model");
    }
    model = it->get<std::string>();
  }
  canonical["model"] = model;

  const json empty = json::object();
  const auto opt_it = body.find("options");
  if (opt_it != body.end() && !opt_it->is_object()) {
    throw RequestError("wrong_type", "'options' must be an object", "options");
  }
  const json& options = opt_it != body.end() ? *opt_it : empty;
  check_fields(options, "options", {"max_duration", "sample_hz", "simulated_duration"});
  const double default_tf = 5.0, default_hz = 100.0;
  const double tf = number_field(options, "options", "max_duration", 0, 60, true, false, &default_tf);
  const double hz = number_field(options, "options", "sample_hz", 1, 1000, false, false, &default_hz);
  // Default: the maneuver plus four pendulum periods, the seed paper's residual window.
  const double window_s =
      tf + 4 * pendulum_period_s(preset(model).geometry, canonical["start"]["hoist"].get<double>());
  const double duration = number_field(options, "options", "simulated_duration", tf,
                                       kMaxSimulatedDuration_s, false, false, &window_s);
  canonical["options"] = {{"max_duration", tf}, {"sample_hz", hz}, {"simulated_duration", duration}};
  return canonical;
}

json SimulationSolver::solve(const json& request, const ProgressFn& progress,
                             const StopFn& should_stop) {
  const auto wall_start = std::chrono::steady_clock::now();
  const CraneModel model = preset(request["model"].get<std::string>());
  const json& options = request["options"];
  const double tf = options["max_duration"].get<double>();
  const double hz = options["sample_hz"].get<double>();

  StartConfiguration start;
  start.slew_rad = deg_to_rad(request["start"]["slew"].get<double>());
  start.luff_rad = deg_to_rad(request["start"]["luff"].get<double>());
  start.cable_m = request["start"]["hoist"].get<double>();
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
  const char* rate_names[] = {"slew_rate", "luff_rate", "hoist_rate"};
  for (const char* n : rate_names) cmd[n] = json::array();
  const long samples = std::lround(tf * hz);
  for (long k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) / hz;
    cmd["t"].push_back(t);
    for (int a = 0; a < kAxisCount; ++a) {
      cmd[rate_names[a]].push_back(to_user(a, commands.axis[a].rate_at(t)));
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

json SimulationSolver::model_presets() const {
  return {{"models",
           {{{"name", "paper-servo"},
             {"description", "the seed paper's 1/16-scale boom crane with its joint servos"}},
            {{"name", "paper-ideal"},
             {"description", "the same crane with ideal actuators (joint = integral of command)"}}}}};
}

}  // namespace swingfree::server
