// `swingfree reproduce`: the seed paper's 2x2 experiment (Method 1/2 x optimized on ideal/servo
// actuators, each flown on the servo model) beside the paper's Tables 4-7, with plots like its
// Figs 5-8 and a markdown report on where and why the figures differ.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include "cli_args.hpp"
#include "cli_io.hpp"
#include "interrupt.hpp"
#include "paper_experiment.hpp"
#include "subcommands.hpp"
#include "svg_plot.hpp"
#include "swingfree/api/input_error.hpp"
#include "swingfree/api/maneuver_result_json.hpp"
#include "swingfree/plan/optimizer.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::cli {

namespace {

using nlohmann::json;

// One case of the experiment, optimized and flown on the servo model.
struct CaseOutcome {
  const ExperimentCase* spec;
  ManeuverRequest request;
  ManeuverResult result;
  ManeuverMetrics paper_plan_on_servo;  // the paper's own parameters flown on our servo model
  RunLog servo_run;                     // the optimized plan on the servo model, for the figure
};

CraneModel servo_model_of(const ManeuverRequest& r) {
  CraneModel m = r.model;
  m.actuators.model = ActuatorModel::servo;
  return m;
}

CaseOutcome run_case(const ExperimentCase& c) {
  CaseOutcome o{&c, experiment_request(c), {}, {}, {}};
  o.result = optimize(o.request, [](double, int) { return !interrupted(); });
  const CraneModel servo = servo_model_of(o.request);
  o.paper_plan_on_servo = evaluate_plan(o.request, paper_plan(c), servo);
  const JointCommands commands = o.result.plan.commands();
  SimulationOptions options;
  options.sample_hz = o.request.sample_hz;
  options.duration_s = default_duration_s(servo, commands, o.request.start);
  o.servo_run = simulate_run(servo, commands, o.request.start, options);
  return o;
}

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

double slew_saturated_speed_deg_s() {
  return rad_to_deg(
      servo_saturated_joint_speed(paper_servo_model().actuators.of(Axis::slew), true));
}

std::string figure_file(const CaseOutcome& o) {
  return "fig" + std::to_string(o.spec->paper.figure) + "_" + o.spec->id + ".svg";
}

// Joint accelerations (commanded, and measured by central differences of the measured joint
// rates) and swing angles over time, like the paper's Figs 5-8.
PlotFigure case_figure(const CaseOutcome& o) {
  const std::vector<Sample>& s = o.servo_run.samples;
  const JointCommands commands = o.result.plan.commands();
  std::vector<double> t, e1, e2;
  for (const Sample& x : s) {
    t.push_back(x.t_s);
    e1.push_back(rad_to_deg(x.swing_tangential_rad));
    e2.push_back(rad_to_deg(x.swing_radial_rad));
  }
  const double tf = o.result.duration_s;
  PlotFigure f{"Fig. " + std::to_string(o.spec->paper.figure) + " (reproduced): " +
                   o.spec->title + ", flown on the servo model",
               "time (s)",
               {}};
  for (Axis a : {Axis::slew, Axis::luff}) {
    const int i = static_cast<int>(a);
    std::vector<double> commanded, measured;
    for (std::size_t k = 0; k < s.size(); ++k) {
      commanded.push_back(rad_to_deg(commands.of(a).segment_at(s[k].t_s).slope));
      const std::size_t lo = k == 0 ? 0 : k - 1, hi = k + 1 < s.size() ? k + 1 : k;
      measured.push_back(hi == lo ? 0.0
                                  : rad_to_deg((s[hi].joint_rate[i] - s[lo].joint_rate[i]) /
                                               (s[hi].t_s - s[lo].t_s)));
    }
    const std::string name = axis_name(a);
    f.panels.push_back({name + " acceleration",
                        "deg/s^2",
                        {{"measured", "#1f77b4", t, measured, false},
                         {"commanded", "#d62728", t, commanded, true}},
                        {o.result.plan.of(a).profile.tf_s}});
  }
  f.panels.push_back({"swing angles (tf dotted)",
                      "deg",
                      {{"tangential e1", "#2ca02c", t, e1, false},
                       {"radial e2", "#9467bd", t, e2, false}},
                      {tf}});
  return f;
}

// Tables 5/7 and the durations, then Tables 4/6, as markdown (also what stdout shows).
std::string results_tables(const std::vector<CaseOutcome>& outcomes) {
  std::ostringstream out;
  out << "| case | duration (s) | paper | residual tang. % | paper | residual rad. % | paper "
         "| tables | servo saturated | final slew error (deg) |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CaseOutcome& o : outcomes) {
    const ManeuverMetrics& m = o.result.metrics_servo;
    const PaperFigures& p = o.spec->paper;
    out << "| " << o.spec->title << " | " << fmt("%.2f", o.result.duration_s) << " | "
        << fmt("%.2f", p.duration_s) << " | " << fmt("%.2f", m.residual_fraction_tangential_pct)
        << " | " << fmt("%.2f", p.residual_tangential_pct) << " | "
        << fmt("%.2f", m.residual_fraction_radial_pct) << " | "
        << fmt("%.2f", p.residual_radial_pct) << " | " << p.parameter_table << ", "
        << p.residual_table << " | " << (m.any_saturated() ? "yes" : "no") << " | "
        << fmt("%+.2f", rad_to_deg(m.final_joint_error[0])) << " |\n";
  }
  out << "\nBasis parameters tp1 / tp2 / tf in s (paper Tables 4 and 6):\n\n"
         "| case | slew | paper slew | luff | paper luff |\n|---|---|---|---|---|\n";
  const auto triple = [](double a, double b, double c) {
    return fmt("%.2f", a) + " / " + fmt("%.2f", b) + " / " + fmt("%.2f", c);
  };
  for (const CaseOutcome& o : outcomes) {
    const BangCoastBang& s = o.result.plan.of(Axis::slew).profile;
    const BangCoastBang& l = o.result.plan.of(Axis::luff).profile;
    const PaperFigures& p = o.spec->paper;
    out << "| " << o.spec->title << " | " << triple(s.tp1_s, s.tp2_s, s.tf_s) << " | "
        << triple(p.slew[0], p.slew[1], p.slew[2]) << " | " << triple(l.tp1_s, l.tp2_s, l.tf_s)
        << " | " << triple(p.luff[0], p.luff[1], p.luff[2]) << " |\n";
  }
  return out.str();
}

// A duration this close to max_duration counts as "at the bound".
constexpr double kAtBound_s = 0.05;

// Whether the paper's plan, flown on this servo model, comes near the paper's own residual: the
// larger components, each plus one percentage point, within a factor of two of each other.
bool paper_plan_agrees(const CaseOutcome& o) {
  const PaperFigures& p = o.spec->paper;
  const double ratio = (o.paper_plan_on_servo.max_residual_fraction_pct() + 1.0) /
                       (std::max(p.residual_tangential_pct, p.residual_radial_pct) + 1.0);
  return ratio >= 0.5 && ratio <= 2.0;
}

// The differences from the paper, each with its reason, from this run's numbers.
std::string differences(const std::vector<CaseOutcome>& outcomes) {
  const double sat = slew_saturated_speed_deg_s();
  std::ostringstream out;
  out << "- **Servo reading.** Table 2 taken literally saturates only above ~1,300 deg/s at the "
         "joint; with the gear ratio N = 100 of docs/physics.md the slew saturates at "
      << fmt("%.2f", sat)
      << " deg/s, consistent with the paper's Method 2 slew peak (~14.5 deg/s). Every figure "
         "here rests on that reading; the paper's crane may differ in details it does not "
         "publish (amplifier limits, friction, its integrator).\n";
  for (const CaseOutcome& o : outcomes) {
    const ManeuverMetrics& m = o.result.metrics_servo;
    const ManeuverMetrics& pp = o.paper_plan_on_servo;
    const PaperFigures& p = o.spec->paper;
    const double peak = rad_to_deg(o.result.plan.of(Axis::slew).profile.peak_rate());
    out << "- **" << o.spec->title << "** (Fig. " << p.figure << "): "
        << fmt("%.2f", o.result.duration_s) << " s against " << fmt("%.2f", p.duration_s)
        << " s, residual " << fmt("%.2f", m.residual_fraction_tangential_pct) << " % / "
        << fmt("%.2f", m.residual_fraction_radial_pct) << " % against "
        << fmt("%.2f", p.residual_tangential_pct) << " % / " << fmt("%.2f", p.residual_radial_pct)
        << " %. The slew peaks at " << fmt("%.2f", peak) << " deg/s ("
        << fmt("%.0f", 100.0 * peak / sat) << " % of the saturated speed). The paper's own "
        << "parameters (Table " << p.parameter_table << ") flown on this servo model leave "
        << fmt("%.2f", pp.residual_fraction_tangential_pct) << " % / "
        << fmt("%.2f", pp.residual_fraction_radial_pct) << " %"
        << (paper_plan_agrees(o)
                ? ", close to the paper's own figure: the two models agree on this plan.\n"
                : ", far from the paper's own figure: this servo model is not the paper's to "
                  "that precision, so its optimum lies elsewhere.\n");
  }
  int at_bound = 0;
  for (const CaseOutcome& o : outcomes) {
    at_bound += time_horizon_s(o.request) - o.result.duration_s < kAtBound_s ? 1 : 0;
  }
  out << "- **Durations.** The paper does not state its time bounds. A longer maneuver swings "
         "less, so the residual objective tends to use the whole bound ("
      << at_bound << " of " << outcomes.size()
      << " cases end within 0.05 s of it; the others stopped in a local optimum below it): the "
         "durations here follow from max_duration "
      << fmt("%.1f", kMethod1MaxDuration_s) << " s (Method 1) and "
      << fmt("%.1f", kMethod2MaxDuration_s)
      << " s (Method 2), chosen to land near the paper's 5.8 s and 4.6 s.\n"
         "- **Size of the Method 2 failure.** How much an ideal-actuator plan swings on the "
         "servo depends on how far, and how long, it commands beyond the saturated speed. The "
         "problem is sharply multimodal (an independent implementation found 17-77 % for the same "
         "setup from different starts), so the paper's 75 % / 36 % is one sample of that spread; "
         "the finding that reproduces is the order of magnitude against the servo-optimized "
         "plan.\n"
         "- **Joint positions.** The paper scores residual swing only and fixes the commanded "
         "distance; on the servo the slew dead-zone (and, after saturating, the creep of the "
         "wound-up position loop) leaves the slew short, as the final slew error column shows. "
         "The paper does not report it; `min_time` (docs/optimizer.md) frees the commanded "
         "distance so that the joint ends where asked.\n"
         "- **Residual window.** The residual fraction is measured over tf to tf + 4 pendulum "
         "periods at 100 Hz samples; the paper does not state its window.\n";
  return out.str();
}

std::string report_markdown(const std::vector<CaseOutcome>& outcomes) {
  std::ostringstream out;
  out << "# Reproduction of the seed paper's experiment\n\n"
         "Generated by `swingfree reproduce`. Maneuver: slew 0 -> 40 deg, luff 65 -> 35 deg, "
         "1 m cable, objective `residual` (the residual cost over tf to tf + 4 periods); each "
         "plan optimized on ideal actuators or on the servo model and flown on the servo model "
         "(paper Table 2, gear ratios 100/100/10). Method 1 avoids saturation (commanded peak "
         "rate <= 0.9 of the saturated speed), max_duration "
      << fmt("%.1f", kMethod1MaxDuration_s)
      << " s; Method 2 allows it, max_duration " << fmt("%.1f", kMethod2MaxDuration_s)
      << " s.\n\n## Results beside the paper (Tables 4-7)\n\n"
      << results_tables(outcomes) << "\n## Figures (like Figs 5-8)\n\n";
  for (const CaseOutcome& o : outcomes) {
    out << "- Fig. " << o.spec->paper.figure << ", " << o.spec->title << ": ![" << o.spec->id
        << "](" << figure_file(o) << ")\n";
  }
  out << "\n## Where and why the figures differ\n\n" << differences(outcomes);
  return out.str();
}

json summary_json(const std::vector<CaseOutcome>& outcomes) {
  json cases = json::array();
  for (const CaseOutcome& o : outcomes) {
    const PaperFigures& p = o.spec->paper;
    const json result = api::maneuver_result_to_json(o.request, o.result);
    cases.push_back({{"id", o.spec->id},
                     {"title", o.spec->title},
                     {"figure", figure_file(o)},
                     {"max_duration_s", time_horizon_s(o.request)},
                     {"duration_s", o.result.duration_s},
                     {"axes", result["axes"]},
                     {"metrics_servo", result["metrics"]["servo"]},
                     {"metrics_model", result["metrics"]["model"]},
                     {"solver", result["solver"]},
                     {"paper_plan_on_servo", api::maneuver_metrics_to_json(o.paper_plan_on_servo)},
                     {"paper",
                      {{"figure", p.figure},
                       {"tables", {p.parameter_table, p.residual_table}},
                       {"duration_s", p.duration_s},
                       {"slew_tp1_tp2_tf_s", p.slew},
                       {"luff_tp1_tp2_tf_s", p.luff},
                       {"residual_fraction_tangential_pct", p.residual_tangential_pct},
                       {"residual_fraction_radial_pct", p.residual_radial_pct}}}});
  }
  return {{"slew_saturated_speed_deg_s", slew_saturated_speed_deg_s()}, {"cases", cases}};
}

const CommandSpec& reproduce_spec() {
  static const CommandSpec spec{
      "reproduce",
      "Reproduce the seed paper's experiment: Method 1 (saturation avoided) and Method 2\n"
      "(allowed), each optimized on ideal actuators and on the servo model and flown on the\n"
      "servo model, printed beside the paper's Tables 4-7.",
      {
          {"out-dir", "DIR",
           "where report.md, reproduce.json and the figures fig5..fig8_*.svg go (created if "
           "missing); default 'reproduction'"},
      },
      "Runs four optimizations (a few seconds); Ctrl-C stops them and writes nothing (exit\n"
      "code 130). Bounds: max_duration 5.9 s (Method 1) and 4.7 s (Method 2);\n"
      "docs/reproduction.md explains them and the differences.\n"};
  return spec;
}

}  // namespace

int run_reproduce(std::span<const std::string> argv) {
  const CommandSpec& spec = reproduce_spec();
  const ParsedArgs args = parse_args(spec, argv);
  if (args.help_requested()) {
    std::cout << help_text(spec);
    return 0;
  }
  const std::filesystem::path dir = args.get("out-dir").value_or("reproduction");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw api::InputError(api::error_code::io_error,
                          "cannot create '" + dir.string() + "': " + ec.message(), "--out-dir");
  }

  std::vector<CaseOutcome> outcomes;
  {
    const InterruptGuard guard;
    for (const ExperimentCase& c : paper_experiment_cases()) {
      std::fprintf(stderr, "reproduce: %s ...\n", c.title.c_str());
      outcomes.push_back(run_case(c));
      if (interrupted()) {
        std::fprintf(stderr, "reproduce: cancelled; nothing written\n");
        return kInterruptedExitCode;
      }
    }
  }

  for (const CaseOutcome& o : outcomes) {
    write_output((dir / figure_file(o)).string(), "--out-dir",
                 [&](std::ostream& out) { write_svg(out, case_figure(o)); });
  }
  write_output((dir / "reproduce.json").string(), "--out-dir",
               [&](std::ostream& out) { out << summary_json(outcomes).dump(1) << "\n"; });
  write_output((dir / "report.md").string(), "--out-dir",
               [&](std::ostream& out) { out << report_markdown(outcomes); });

  std::cout << "Seed paper experiment, each plan flown on the servo model (paper values beside "
               "ours):\n\n"
            << results_tables(outcomes) << "\nReport, figures and JSON in " << dir.string()
            << "/\n";
  return 0;
}

}  // namespace swingfree::cli
