// `swingfree optimize`: one maneuver optimization from a request JSON file, written as the result
// JSON and optionally as a command CSV for `swingfree simulate --commands`. Progress on stderr;
// Ctrl-C or SIGTERM cancels and writes nothing.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "interrupt.hpp"
#include "subcommands.hpp"
#include "swingfree/api/maneuver_json.hpp"
#include "swingfree/api/maneuver_result_json.hpp"
#include "swingfree/api/run_log_csv.hpp"
#include "swingfree/core/optimizer.hpp"

namespace swingfree::cli {

namespace {

// Optimization progress on stderr: on a terminal one line rewritten at most ten times a second,
// otherwise a plain line for every tenth of the evaluation budget.
class OptimizeProgress {
 public:
  OptimizeProgress() : terminal_(isatty(STDERR_FILENO) == 1), start_(Clock::now()) {}

  void update(double fraction, int evaluations) {
    const Clock::time_point now = Clock::now();
    if (terminal_) {
      if (now - last_print_ < std::chrono::milliseconds(100)) return;
      last_print_ = now;
    } else {
      const int tenth = static_cast<int>(fraction * 10.0);
      if (tenth <= printed_tenth_) return;
      printed_tenth_ = tenth;
    }
    std::fprintf(stderr, "%soptimize: %3.0f %% of the budget, %d evaluations, %.1f s%s",
                 terminal_ ? "\r" : "", 100.0 * fraction, evaluations, elapsed_s(now),
                 terminal_ ? "  " : "\n");
    std::fflush(stderr);
    printed_ = true;
  }

  // Ends a rewritten line so that the next message starts on its own.
  void finish() const {
    if (terminal_ && printed_) std::fputc('\n', stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed_s(Clock::time_point now) const {
    return std::chrono::duration<double>(now - start_).count();
  }

  bool terminal_;
  Clock::time_point start_;
  Clock::time_point last_print_{};
  int printed_tenth_{0};
  bool printed_{false};
};

const CommandSpec& optimize_spec() {
  static const CommandSpec spec{
      "optimize",
      "Optimize a swing-free maneuver (bang-coast-bang commands per axis, the crane simulation\n"
      "in the loop) and write the result JSON: basis parameters, duration, metrics on the\n"
      "optimization model and on the servo model, command history, solver info.",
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
      "field), 1 internal error.\n\n"
      "Example:\n"
      "  swingfree optimize --request examples/paper_request.json --out maneuver.json \\\n"
      "      --commands-csv cmd.csv\n"};
  return spec;
}

void print_summary(const ManeuverResult& res) {
  const ManeuverMetrics& s = res.metrics_servo;
  std::fprintf(stderr,
               "optimize: %.3f s maneuver; on the servo model residual %.3g %% / %.3g %% "
               "(tangential / radial); %d evaluations in %.2f s (%s)\n",
               res.duration_s, s.residual_fraction_tangential_pct, s.residual_fraction_radial_pct,
               res.solver.evaluations, res.solver.wall_time_s, res.solver.stop_reason.c_str());
  if (!res.solver.feasible) {
    std::fprintf(stderr, "optimize: warning: no plan met the tolerances; the result is the best "
                         "one found\n");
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
  OptimizeProgress progress;
  const ManeuverResult result = optimize(request, [&](double fraction, int evaluations) {
    progress.update(fraction, evaluations);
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
  return 0;
}

}  // namespace swingfree::cli
