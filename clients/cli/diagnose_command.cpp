// `swingfree diagnose`: where the gap between a nominal model and measured runs lies, which
// unmodelled effect causes it and how far it shrinks on held-out runs (docs/diagnosis.md).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "diagnosis_html.hpp"
#include "interrupt.hpp"
#include "progress_line.hpp"
#include "subcommands.hpp"
#include "swingfree/api/diagnosis_json.hpp"
#include "swingfree/api/diagnosis_runs.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::cli {

namespace {

namespace code = api::error_code;

const CommandSpec& diagnose_spec() {
  static const CommandSpec spec{
      "diagnose",
      "Compare measured runs with a nominal model: where the sim-to-real gap lies (stage,\n"
      "channel, phase), which unmodelled effect of the library causes it (fitted parameters,\n"
      "confidence), and how far it shrinks on runs not used to fit it.",
      {
          {"model", "M", "nominal model: preset name (paper-servo, paper-ideal) or model JSON file",
           true},
          {"runs", "FILE...", "measured run-log CSVs (t,cmd_slew_rate,...,swing_radial)", true,
           true},
          {"holdout", "FILE...",
           "runs kept back for scoring only (default: leave-one-run-out over every run)", false,
           true},
          {"report", "FILE", "report JSON to write ('-' for stdout)", true},
          {"calibrated-model", "FILE", "the nominal model plus the selected effects, as model JSON"},
          {"html", "FILE", "HTML report: signals, localization heat map, candidate ranking"},
          {"max-effects", "N", "forward selection keeps at most N effects; default 3"},
      },
      "Each run is simulated on its own uniform sample grid from its first row; runs may differ\n"
      "in length and rate. At least two runs are needed (one to fit, one to score). A run whose\n"
      "commands are all zero is rejected. Exit codes: 0 ok, 2 bad input, 1 internal error,\n"
      "130 interrupted.\n\n"
      "Example:\n"
      "  swingfree diagnose --model nominal.json --runs r1.csv r2.csv r3.csv r4.csv \\\n"
      "      --holdout r5.csv --report report.json --calibrated-model calibrated.json\n"};
  return spec;
}

MeasuredRun load_run(const std::string& file, const std::string& option) {
  std::istringstream in(read_text_file(file, option));
  return with_source(file, [&] { return api::read_measured_run(in, file); });
}

int max_effects(const ParsedArgs& args) {
  const auto text = args.get("max-effects");
  if (!text) return DiagnosisOptions{}.max_effects;
  const double v = parse_number(*text, "--max-effects");
  if (v < 0.0 || v > 14.0 || v != static_cast<int>(v)) {
    throw api::InputError(code::out_of_range, "must be an integer in [0, 14], got " + *text,
                          "--max-effects");
  }
  return static_cast<int>(v);
}

void print_summary(const DiagnosisReport& r) {
  std::cout << api::diagnosis_summary(r) << "\n";
  const std::size_t shown = std::min<std::size_t>(r.candidates.size(), 5);
  if (shown == 0) return;
  std::cout << "\ncandidates (best first):\n";
  for (std::size_t i = 0; i < shown; ++i) {
    const CandidateScore& s = r.candidates[i];
    char line[200];
    if (s.heldout_scored) {
      std::snprintf(line, sizeof line, "  %-26s held-out %.3f -> %.3f deg (%+.0f %%), confidence %.2f",
                    s.candidate.label().c_str(), rad_to_deg(s.heldout_rms_before_rad),
                    rad_to_deg(s.heldout_rms_after_rad), -s.shrink_pct, s.confidence);
    } else {
      std::snprintf(line, sizeof line, "  %-26s screened out", s.candidate.label().c_str());
    }
    std::cout << line << "\n";
  }
}

}  // namespace

int run_diagnose(std::span<const std::string> argv) {
  const CommandSpec& spec = diagnose_spec();
  const ParsedArgs args = parse_args(spec, argv);
  if (args.help_requested()) {
    std::cout << help_text(spec);
    return 0;
  }
  const CraneModel nominal = load_model(*args.get("model"), "--model");

  // Runs, then held-out runs (a file given in both lists is one run).
  std::vector<std::string> files = args.get_list("runs");
  DiagnosisOptions options;
  options.max_effects = max_effects(args);
  for (const std::string& f : args.get_list("holdout")) {
    auto it = std::find(files.begin(), files.end(), f);
    if (it == files.end()) it = files.insert(files.end(), f);
    options.holdout.push_back(static_cast<std::size_t>(it - files.begin()));
  }
  std::vector<MeasuredRun> runs;
  for (const std::string& f : files) runs.push_back(load_run(f, "--runs"));
  api::check_diagnosis_input(runs, options);

  DiagnosisReport report;
  {
    const InterruptGuard guard;
    try {
      ProgressLine progress;
      report = diagnose(nominal, runs, options, [&](const std::string& step, double fraction) {
        char text[160];
        std::snprintf(text, sizeof text, "diagnose: %3.0f %% %s", 100.0 * fraction, step.c_str());
        progress.show(text, static_cast<long>(fraction * 10.0));
        return !interrupted();
      });
      progress.finish();
    } catch (const DiagnosisCancelled&) {
      std::cerr << "swingfree diagnose: interrupted; nothing written\n";
      return kInterruptedExitCode;
    }
  }

  const nlohmann::json json = api::diagnosis_report_json(report, runs);
  write_output(*args.get("report"), "--report",
               [&](std::ostream& out) { out << json.dump(2) << "\n"; });
  if (const auto file = args.get("calibrated-model")) {
    write_output(*file, "--calibrated-model", [&](std::ostream& out) {
      out << api::model_to_json(report.calibrated_model).dump(2) << "\n";
    });
  }
  if (const auto file = args.get("html")) {
    write_output(*file, "--html",
                 [&](std::ostream& out) { write_diagnosis_html(out, report, runs, nominal); });
  }
  if (*args.get("report") != "-") print_summary(report);
  return 0;
}

}  // namespace swingfree::cli
