// `swingfree optimize`: one maneuver optimization from a request JSON file, written as the result
// JSON and optionally as a command CSV for `swingfree simulate --commands`. Progress on stderr;
// Ctrl-C or SIGTERM cancels and writes nothing.
#include <cstdio>
#include <iostream>
#include <string>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "interrupt.hpp"
#include "progress_line.hpp"
#include "subcommands.hpp"
#include "swingfree/api/maneuver_json.hpp"
#include "swingfree/api/maneuver_result_json.hpp"
#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree::cli {

namespace {

// A deterministic answer that misses its tolerances: distinct from bad input (2) and errors (1).
constexpr int kInfeasibleExitCode = 3;

const CommandSpec& optimize_spec() {
  static const CommandSpec spec{
      "optimize",
      "Optimize a swing-free maneuver (per axis speed-limited pulses, a shaped speed step or\n"
      "a bang-coast-bang command, the crane simulation in the loop) and write the result JSON:\n"
      "basis parameters, duration, the reference duration (the speed-limited optimum of the\n"
      "linear pendulum), metrics on the optimization model and on the servo model, command\n"
      "history, solver info. min_time (the default) finds the shortest plan that meets the\n"
      "tolerances, in both of its families unless options.basis names one; without\n"
      "options.max_duration the time horizon follows from the request.",
      {
          {"request", "FILE",
           "request JSON: start, end (slew deg, luff deg, hoist m), model, objective "
           "(residual, min_time), options (docs/cli.md)",
           true},
          {"out", "FILE", "result JSON to write, '-' for stdout (written atomically)", true},
          {"commands-csv", "FILE",
           "also write the command history as CSV (t,cmd_slew_rate,cmd_luff_rate,"
           "cmd_hoist_rate in s, deg/s, deg/s, m/s), usable by 'swingfree simulate --commands'"},
      },
      "Progress goes to stderr. Ctrl-C (or SIGTERM) cancels within milliseconds and writes\n"
      "nothing (exit code 130). Exit codes: 0 ok, 2 bad input (the message names the\n"
      "field), 3 no plan met the tolerances (the result is still written, with\n"
      "solver.feasible false and the missed tolerances in solver.violations), 1 internal\n"
      "error.\n\n"
      "Example:\n"
      "  swingfree optimize --request examples/paper_request.json --out maneuver.json \\\n"
      "      --commands-csv cmd.csv\n"};
  return spec;
}

void print_summary(const ManeuverResult& res) {
  const ManeuverMetrics& s = res.metrics_servo;
  std::fprintf(stderr,
               "optimize: %.3f s maneuver (reference %.3f s); on the servo model residual %.3g %% "
               "/ %.3g %% (tangential / radial); %d evaluations in %.2f s (%s)\n",
               res.duration_s, res.reference_duration_s, s.residual_fraction_tangential_pct,
               s.residual_fraction_radial_pct,
               res.solver.evaluations, res.solver.wall_time_s, res.solver.stop_reason.c_str());
  for (const std::string& v : res.solver.violations) {
    std::fprintf(stderr, "optimize: tolerance missed: %s\n", v.c_str());
  }
  if (!res.solver.feasible) {
    std::fprintf(stderr, "optimize: no plan met the tolerances; the result written is the best "
                         "one found (exit code %d)\n",
                 kInfeasibleExitCode);
  }
}

}  // namespace

int run_optimize(std::span<const std::string> argv) {
  const CommandSpec& spec = optimize_spec();
  const ParsedArgs args = parse_args(spec, argv);
  if (args.help_requested()) {
    std::cout << help_text(spec);
    return 0;
  }
  const std::string request_file = *args.get("request");
  const std::string text = read_text_file(request_file, "--request");
  const ManeuverRequest request =
      with_source(request_file, [&] { return api::parse_maneuver_request_text(text); });

  // The guard lasts through the writing too: a late Ctrl-C then cannot leave a temporary file.
  const InterruptGuard guard;
  ProgressLine progress;
  const ManeuverResult result = optimize(request, [&](double fraction, int evaluations) {
    char text[128];
    std::snprintf(text, sizeof text, "optimize: %3.0f %% of the budget, %d evaluations, %.1f s",
                  100.0 * fraction, evaluations, progress.elapsed_s());
    progress.show(text, static_cast<long>(fraction * 10.0));
    return !interrupted();
  });
  progress.finish();
  if (result.solver.cancelled) {
    std::fprintf(stderr, "optimize: cancelled after %d evaluations; nothing written\n",
                 result.solver.evaluations);
    return kInterruptedExitCode;
  }

  const std::string json_text = api::maneuver_result_to_json(request, result).dump(1);
  write_output(*args.get("out"), "--out", [&](std::ostream& out) { out << json_text << "\n"; });
  if (const auto csv = args.get("commands-csv")) {
    const CommandHistory& h = result.commands;
    write_output(*csv, "--commands-csv", [&](std::ostream& out) {
      api::write_command_csv(out, h.t_s, h.slew_rate_rad_s, h.luff_rate_rad_s, h.hoist_rate_m_s);
    });
  }
  print_summary(result);
  return result.solver.feasible ? 0 : kInfeasibleExitCode;
}

}  // namespace swingfree::cli
