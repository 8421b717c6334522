#include "diagnosis_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "svg_plot.hpp"
#include "swingfree/api/diagnosis_json.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree::cli {

namespace {

std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

// One channel's signal in user units (deg, or m for the hoist).
std::vector<double> channel_values(int channel,
                                   const std::array<std::vector<double>, kAxisCount>& joint,
                                   const std::vector<double>& e1, const std::vector<double>& e2) {
  const std::vector<double>& v = channel < kAxisCount ? joint[channel] : (channel == 3 ? e1 : e2);
  std::vector<double> out(v);
  if (channel != 2) {
    std::transform(out.begin(), out.end(), out.begin(), [](double x) { return rad_to_deg(x); });
  }
  return out;
}

std::vector<double> measured_values(int channel, const MeasuredRun& run) {
  return channel_values(channel, run.joint, run.swing_tangential_rad, run.swing_radial_rad);
}

std::vector<double> signal_values(int channel, const RunSignals& s) {
  return channel_values(channel, s.joint, s.swing_tangential_rad, s.swing_radial_rad);
}

PlotFigure run_figure(const MeasuredRun& run, const RunSignals& nominal,
                      const RunSignals& calibrated, const std::string& title) {
  PlotFigure fig;
  fig.title = title;
  fig.x_label = "t (s)";
  std::vector<double> t(run.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = k / run.sample_hz;
  for (int c = 0; c < 5; ++c) {
    const Channel ch = static_cast<Channel>(c);
    PlotPanel p;
    p.title = channel_name(ch);
    p.y_label = c == 2 ? "cable (m)" : std::string(channel_name(ch)) + " (deg)";
    p.series.push_back({"measured", "#222222", t, measured_values(c, run)});
    if (nominal.completed) {
      p.series.push_back({"nominal", "#d62728", t, signal_values(c, nominal), true});
    }
    if (calibrated.completed) {
      p.series.push_back({"calibrated", "#1f77b4", t, signal_values(c, calibrated)});
    }
    fig.panels.push_back(std::move(p));
  }
  return fig;
}

// RMS of a model's signal minus the measured one (user units), or NaN if the simulation failed.
double rms_error(const std::vector<double>& model, const std::vector<double>& measured) {
  if (model.size() != measured.size() || model.empty()) return std::nan("");
  double sse = 0.0;
  for (std::size_t k = 0; k < model.size(); ++k) sse += std::pow(model[k] - measured[k], 2);
  return std::sqrt(sse / model.size());
}

// The held-out run's errors per channel: what the plot above it shows, in numbers.
void write_heldout_errors(std::ostream& out, const MeasuredRun& run, const RunSignals& nominal,
                          const RunSignals& calibrated) {
  out << "<table class=\"heldout\"><tr><th>channel</th><th>RMS nominal − measured</th>"
         "<th>RMS calibrated − measured</th></tr>\n";
  for (int c = 0; c < 5; ++c) {
    const std::vector<double> measured = measured_values(c, run);
    const char* unit = c == 2 ? " m" : " deg";
    out << "<tr><td>" << channel_name(static_cast<Channel>(c)) << "</td><td>"
        << fmt("%.4g", nominal.completed ? rms_error(signal_values(c, nominal), measured)
                                         : std::nan(""))
        << unit << "</td><td>"
        << fmt("%.4g", calibrated.completed ? rms_error(signal_values(c, calibrated), measured)
                                            : std::nan(""))
        << unit << "</td></tr>\n";
  }
  out << "</table>\n";
}

// The first held-out run against the nominal model and the model its split calibrated without it.
void write_heldout_run(std::ostream& out, const DiagnosisReport& report,
                       const std::vector<MeasuredRun>& runs, const CraneModel& nominal) {
  const auto fold = std::find_if(report.folds.begin(), report.folds.end(),
                                 [](const HeldOutFold& f) { return !f.heldout_runs.empty(); });
  if (fold == report.folds.end()) return;
  const MeasuredRun& run = runs[fold->heldout_runs.front()];
  const RunSignals nominal_signals = simulate_signals(nominal, run);
  const RunSignals calibrated_signals = simulate_signals(fold->calibrated_model, run);
  out << "<h2 id=\"heldout-run\">Held-out run " << escape(run.name) << "</h2>\n<p>Measured, "
      << "nominal and calibrated; the calibrated model is the one fitted on the "
      << runs.size() - fold->heldout_runs.size() << " other runs, without " << escape(run.name)
      << ".</p>\n";
  write_svg(out, run_figure(run, nominal_signals, calibrated_signals,
                            "held-out run " + run.name + ": measured, nominal and calibrated"));
  out << "\n";
  write_heldout_errors(out, run, nominal_signals, calibrated_signals);
}

// The localization as a table: rows stage x channel, columns phases, cells shaded by share.
void write_heat_map(std::ostream& out, const StageAnalysis& a, const std::string& title) {
  out << "<h3>" << escape(title) << "</h3>\n<table class=\"heat\"><tr><th>stage</th><th>channel</th>";
  for (int p = 0; p < kPhaseCount; ++p) out << "<th>" << phase_name(static_cast<Phase>(p)) << "</th>";
  out << "</tr>\n";
  for (std::size_t i = 0; i < a.cells.size(); i += kPhaseCount) {
    out << "<tr><td>" << stage_name(a.cells[i].stage) << "</td><td>"
        << channel_name(a.cells[i].channel) << "</td>";
    for (int p = 0; p < kPhaseCount; ++p) {
      const double share = a.cells[i + p].share;
      const int shade = 255 - static_cast<int>(std::clamp(share, 0.0, 1.0) * 200.0);
      out << "<td style=\"background:rgb(255," << shade << "," << shade << ")\">"
          << fmt("%.1f %%", 100.0 * share) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</table>\n";
}

void write_candidates(std::ostream& out, const DiagnosisReport& r) {
  out << "<h2>Candidates (first round, best first)</h2>\n<table><tr><th>effect</th><th>stage</th>"
         "<th>axis</th><th>parameters</th><th>held-out before (deg)</th><th>held-out after "
         "(deg)</th><th>shrink</th><th>gap removed</th><th>confidence</th></tr>\n";
  for (const CandidateScore& s : r.candidates) {
    out << "<tr><td>" << effect_name(s.candidate.effect) << "</td><td>"
        << stage_name(s.candidate.stage()) << "</td><td>"
        << (s.candidate.axis ? axis_name(*s.candidate.axis) : "") << "</td><td>"
        << escape(api::effect_params_json(s.candidate, s.values).dump()) << "</td>";
    if (s.heldout_scored) {
      out << "<td>" << fmt("%.3f", rad_to_deg(s.heldout_rms_before_rad)) << "</td><td>"
          << fmt("%.3f", rad_to_deg(s.heldout_rms_after_rad)) << "</td><td>"
          << fmt("%.0f %%", s.shrink_pct) << "</td><td>"
          << fmt("%.0f %%", s.heldout_gap_removed_pct) << "</td><td>"
          << fmt("%.2f", s.confidence) << "</td>";
    } else {
      out << "<td colspan=\"5\">screened out (in-sample gap removed "
          << fmt("%.0f %%", s.insample_gap_removed_pct) << ")</td>";
    }
    out << "</tr>\n";
  }
  out << "</table>\n";
}

}  // namespace

void write_diagnosis_html(std::ostream& out, const DiagnosisReport& report,
                          const std::vector<MeasuredRun>& runs, const CraneModel& nominal) {
  out << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>swingfree diagnosis</title>\n"
         "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:"
         "collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;font-size:90%}"
         "</style></head><body>\n<h1>Sim-to-real gap diagnosis</h1>\n<p><b>"
      << escape(api::diagnosis_summary(report)) << "</b></p>\n";
  write_heat_map(out, report.nominal, "Localization of the gap: nominal model");
  write_heat_map(out, report.calibrated, "Remainder: calibrated model");
  write_candidates(out, report);
  write_heldout_run(out, report, runs, nominal);
  out << "<h2>Signals, in sample</h2>\n<p>Every run against the calibrated model fitted on all "
         "runs.</p>\n";
  for (const MeasuredRun& run : runs) {
    write_svg(out, run_figure(run, simulate_signals(nominal, run),
                              simulate_signals(report.calibrated_model, run),
                              "run " + run.name + ": measured, nominal and calibrated"));
    out << "\n";
  }
  out << "</body></html>\n";
}

}  // namespace swingfree::cli
