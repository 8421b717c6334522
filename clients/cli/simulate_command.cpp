// `swingfree simulate`: one crane run from joint-rate commands (a CSV command file or a
// bang-coast-bang spec) on a model, written as a run-log CSV.
#include <iostream>
#include <sstream>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "subcommands.hpp"
#include "swingfree/api/bcb_json.hpp"
#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/api/start_configuration.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::cli {

namespace {

namespace code = api::error_code;

// More samples than this is a mistake in --duration or --sample-hz, not a run to keep in memory.
constexpr double kMaxSamples = 1e7;

const CommandSpec& simulate_spec() {
  static const CommandSpec spec{
      "simulate",
      "Simulate a crane run (joint servos or ideal actuators, payload swing) and write its run\n"
      "log CSV: t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,\n"
      "swing_radial in s, deg/s, deg/s, m/s, deg, deg, m, deg, deg.",
      {
          {"model", "M",
           "preset name (paper-servo, paper-ideal) or model JSON file; default paper-servo"},
          {"commands", "FILE",
           "command CSV: header with t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate (s, deg/s, "
           "deg/s, m/s), rates linear between rows, zero after the last"},
          {"bcb", "FILE",
           "bang-coast-bang spec JSON instead of --commands: per axis tp1, tp2, tf (s), "
           "dist (deg; hoist m)"},
          {"start", "SLEW,LUFF,HOIST",
           "start configuration: slew deg, luff deg in (0, 90), cable length m > 0", true},
          {"duration", "S",
           "simulated time in s; default: end of the commands + 4 pendulum periods"},
          {"sample-hz", "HZ", "output samples per second; default 100"},
          {"out", "FILE", "run-log CSV to write, '-' for stdout (written atomically)", true},
      },
      "Exactly one of --commands and --bcb is required. The run starts at rest, servos in\n"
      "equilibrium, joints at --start. Exit codes: 0 ok, 2 bad input, 1 internal error.\n\n"
      "Example:\n"
      "  swingfree simulate --model paper-servo --bcb examples/paper_bcb.json \\\n"
      "      --start=0,65,1.0 --out run.csv\n"};
  return spec;
}

JointCommands load_commands(const ParsedArgs& args) {
  const bool csv = args.has("commands"), bcb = args.has("bcb");
  if (csv == bcb) {
    throw api::InputError(code::invalid_option,
                          csv ? "give either --commands or --bcb, not both"
                              : "one of --commands FILE or --bcb FILE is required",
                          csv ? "--bcb" : "--commands");
  }
  if (csv) {
    const std::string file = *args.get("commands");
    std::istringstream in(read_text_file(file, "--commands"));
    return with_source(file, [&] { return api::read_command_csv(in); });
  }
  const std::string file = *args.get("bcb");
  const std::string text = read_text_file(file, "--bcb");
  return with_source(file, [&] { return api::bcb_commands_from_text(text); });
}

double positive_option(const ParsedArgs& args, const std::string& name, double fallback) {
  const auto text = args.get(name);
  if (!text) return fallback;
  const double v = parse_number(*text, "--" + name);
  if (!(v > 0.0)) {
    throw api::InputError(code::out_of_range, "must be > 0, got " + *text, "--" + name);
  }
  return v;
}

}  // namespace

int run_simulate(std::span<const std::string> argv) {
  const CommandSpec& spec = simulate_spec();
  const ParsedArgs args = parse_args(spec, argv);
  if (args.help_requested()) {
    std::cout << help_text(spec);
    return 0;
  }

  const CraneModel model = load_model(args.get("model").value_or("paper-servo"), "--model");
  const std::vector<double> start_values = parse_number_list(*args.get("start"), 3, "--start");
  const StartConfiguration start =
      api::start_configuration(start_values[0], start_values[1], start_values[2], "--start");
  const JointCommands commands = load_commands(args);
  const std::string commands_option = args.has("bcb") ? "--bcb" : "--commands";
  api::check_commanded_cable(commands, start, commands_option);

  SimulationOptions options;
  options.sample_hz = positive_option(args, "sample-hz", options.sample_hz);
  options.duration_s =
      positive_option(args, "duration", default_duration_s(model, commands, start));
  if (options.duration_s * options.sample_hz > kMaxSamples) {
    std::ostringstream message;
    message << options.duration_s << " s at " << options.sample_hz
            << " Hz asks for more than 1e7 samples";
    throw api::InputError(code::out_of_range, message.str(),
                          args.has("sample-hz") ? "--sample-hz" : "--duration");
  }

  const RunLog run = simulate_run(model, commands, start, options);
  if (run.status == SimulationStatus::diverged) {
    const double t_last = run.samples.empty() ? 0.0 : run.samples.back().t_s;
    throw api::InputError("simulation_diverged",
                          "the simulation diverged after t = " + std::to_string(t_last) +
                              " s (non-finite state); check the model and the commands",
                          "");
  }
  write_output(*args.get("out"), "--out",
               [&](std::ostream& out) { api::write_run_log_csv(out, run.samples); });
  return 0;
}

}  // namespace swingfree::cli
