#include "swingfree/api/diagnosis_json.hpp"

#include <cmath>
#include <cstdio>

#include "swingfree/sim/units.hpp"

namespace swingfree::api {

namespace {

using nlohmann::json;

bool angular(const EffectCandidate& c) { return !c.axis || *c.axis != Axis::hoist; }

// The parameter's key with its user unit, and the factor from SI to that unit.
std::pair<std::string, double> user_param(const EffectCandidate& c, const EffectParam& p) {
  const double per_deg = rad_to_deg(1.0);
  switch (p.unit) {
    case ParamUnit::joint: return angular(c) ? std::pair{p.name + "_deg", per_deg} : std::pair{p.name + "_m", 1.0};
    case ParamUnit::joint_rate:
      return angular(c) ? std::pair{p.name + "_deg_s", per_deg} : std::pair{p.name + "_m_s", 1.0};
    case ParamUnit::motor_rate: return {p.name + "_motor_deg_s", per_deg};
    case ParamUnit::angle: return {p.name + "_deg", per_deg};
    case ParamUnit::volt: return {p.name + "_V", 1.0};
    case ParamUnit::second: return {p.name + "_s", 1.0};
    case ParamUnit::per_second: return {p.name + "_per_s", 1.0};
    case ParamUnit::per_metre: return {p.name + "_per_m", 1.0};
    case ParamUnit::metre: return {p.name + "_m", 1.0};
    case ParamUnit::metre_per_s2: return {p.name + "_mps2", 1.0};
    case ParamUnit::ratio: return {p.name, 1.0};
  }
  return {p.name, 1.0};
}

// The unit a parameter is shown in by the summary line.
std::string unit_text(const EffectCandidate& c, const EffectParam& p) {
  switch (p.unit) {
    case ParamUnit::joint: return angular(c) ? "°" : " m";
    case ParamUnit::joint_rate: return angular(c) ? "°/s" : " m/s";
    case ParamUnit::motor_rate: return "°/s (motor)";
    case ParamUnit::angle: return "°";
    case ParamUnit::volt: return " V";
    case ParamUnit::second: return " s";
    case ParamUnit::per_second: return " 1/s";
    case ParamUnit::per_metre: return " 1/m";
    case ParamUnit::metre: return " m";
    case ParamUnit::metre_per_s2: return " m/s²";
    case ParamUnit::ratio: return "";
  }
  return "";
}

double deg(double rad) { return rad_to_deg(rad); }

json cell_json(const GapCell& c) {
  return {{"stage", stage_name(c.stage)},
          {"channel", channel_name(c.channel)},
          {"phase", phase_name(c.phase)},
          {"share", c.share}};
}

json localization_json(const StageAnalysis& a) {
  json cells = json::array();
  for (const GapCell& c : a.cells) cells.push_back(cell_json(c));
  return cells;
}

json figures_json(const GapFigures& f) {
  return {{"actuator_joint_rms", {{"slew_deg", deg(f.joint_rms[0])},
                                  {"luff_deg", deg(f.joint_rms[1])},
                                  {"hoist_m", f.joint_rms[2]}}},
          {"payload_swing_rms_deg", {{"swing_tangential", deg(f.payload_swing_rms_rad[0])},
                                     {"swing_radial", deg(f.payload_swing_rms_rad[1])}}},
          {"full_chain_swing_rms_deg", {{"swing_tangential", deg(f.full_swing_rms_rad[0])},
                                        {"swing_radial", deg(f.full_swing_rms_rad[1])},
                                        {"both", deg(f.full_chain_rms_rad)}}}};
}

// The keys of the parameters the runs do not pin down.
json unidentified_json(const CandidateScore& s) {
  json out = json::array();
  for (std::size_t i = 0; i < s.identified.size() && i < s.candidate.params.size(); ++i) {
    if (!s.identified[i]) out.push_back(user_param(s.candidate, s.candidate.params[i]).first);
  }
  return out;
}

json candidate_json(const CandidateScore& s) {
  json j = {{"effect", effect_name(s.candidate.effect)},
            {"stage", stage_name(s.candidate.stage())},
            {"axis", s.candidate.axis ? json(axis_name(*s.candidate.axis)) : json(nullptr)},
            {"params", effect_params_json(s.candidate, s.values)},
            {"unidentified_params", unidentified_json(s)},
            {"insample_rms_deg", deg(s.insample_rms_rad)},
            {"insample_gap_removed_pct", s.insample_gap_removed_pct},
            {"heldout_scored", s.heldout_scored},
            {"heldout_rms_before_deg", deg(s.heldout_rms_before_rad)},
            {"fit_status", s.fit_status}};
  // A candidate screened out before held-out scoring has no held-out figures: null.
  const auto scored = [&](double v) { return s.heldout_scored ? json(v) : json(nullptr); };
  j["heldout_rms_after_deg"] = scored(deg(s.heldout_rms_after_rad));
  j["shrink_pct"] = scored(s.shrink_pct);
  j["heldout_gap_removed_pct"] = scored(s.heldout_gap_removed_pct);
  j["confidence"] = scored(s.confidence);
  j["significant"] = s.heldout_scored && s.significant;
  return j;
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// "the slew actuator during coast (71 %)" or "the payload (swing_radial) during residual (60 %)".
std::string where_text(const GapCell& c) {
  std::string s = "the ";
  if (c.stage == Stage::actuator) {
    s += std::string(channel_name(c.channel)) + " actuator";
  } else {
    s += std::string(stage_name(c.stage)) + " (" + channel_name(c.channel) + ")";
  }
  return s + " during " + phase_name(c.phase) + " (" + format("%.0f", 100.0 * c.share) + " %)";
}

std::string params_text(const CandidateScore& s) {
  std::string out;
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    const EffectParam& p = s.candidate.params[i];
    const double factor = user_param(s.candidate, p).second;
    out += (i ? ", " : "") + (s.candidate.axis ? std::string(axis_name(*s.candidate.axis)) + " " : "") +
           p.name + " ≈ " + format("%.3g", s.values[i] * factor) + unit_text(s.candidate, p);
    if (i < s.identified.size() && !s.identified[i]) out += " (not pinned down by these runs)";
  }
  return out;
}

}  // namespace

json effect_params_json(const EffectCandidate& candidate, const std::vector<double>& values) {
  json out = json::object();
  for (std::size_t i = 0; i < candidate.params.size() && i < values.size(); ++i) {
    const auto [key, factor] = user_param(candidate, candidate.params[i]);
    out[key] = values[i] * factor;
  }
  return out;
}

namespace {

// Runs behind each held-out prediction's fits: all but the one held out, or all but the split's.
std::size_t fitted_on_runs(const DiagnosisReport& r, std::size_t runs) {
  return runs - (r.leave_one_out ? 1 : r.heldout_runs.size());
}

}  // namespace

json diagnosis_report_json(const DiagnosisReport& r, const std::vector<MeasuredRun>& runs) {
  json candidates = json::array();
  for (const CandidateScore& s : r.candidates) candidates.push_back(candidate_json(s));
  json effects = json::array(), selected = json::array();
  for (const CandidateScore& s : r.selected) {
    effects.push_back(effect_name(s.candidate.effect));
    selected.push_back(candidate_json(s));
  }
  json names = json::array(), heldout = json::array();
  for (const MeasuredRun& run : runs) names.push_back(run.name);
  for (std::size_t i : r.heldout_runs) heldout.push_back(runs[i].name);
  return {
      {"where", cell_json(r.nominal.where())},
      {"localization", localization_json(r.nominal)},
      {"candidates", std::move(candidates)},
      {"verdict",
       {{"effects", std::move(effects)},
        {"selected", std::move(selected)},
        {"significant_gap", r.significant_gap},
        {"heldout_rms_before_deg", deg(r.heldout_rms_before_rad)},
        {"heldout_rms_after_deg", deg(r.heldout_rms_after_rad)},
        {"heldout_shrink_pct", r.heldout_shrink_pct},
        {"heldout_joint_rms_before_floors", r.heldout_joint_rms_before_floors},
        {"heldout_joint_rms_after_floors", r.heldout_joint_rms_after_floors},
        {"unexplained_pct", r.unexplained_pct},
        {"unexplained", r.unexplained},
        {"unexplained_where", r.unexplained ? cell_json(r.unexplained_where) : json(nullptr)},
        {"free_swing_off_mode_deg", deg(r.free_swing_off_mode_rad)},
        {"free_swing_mode_missing", r.free_swing_mode_missing},
        {"tip_compliance_s2", {{"slew", r.tip_compliance_s2[0]}, {"luff", r.tip_compliance_s2[1]}}},
        {"tip_compliance_swing_deg", deg(r.tip_compliance_swing_rad)},
        {"tip_compliance_missing", r.tip_compliance_missing}}},
      {"remainder",
       {{"where", cell_json(r.calibrated.where())},
        {"localization", localization_json(r.calibrated)}}},
      {"figures",
       {{"nominal", figures_json(r.nominal.figures)},
        {"calibrated", figures_json(r.calibrated.figures)}}},
      // What the held-out figures rest on: how many runs are scored, each predicted by fits on how
      // many others.
      {"heldout",
       {{"mode", r.leave_one_out ? "leave_one_run_out" : "explicit"},
        {"runs", heldout},
        {"run_count", r.heldout_runs.size()},
        {"fitted_on_runs", fitted_on_runs(r, runs.size())}}},
      {"noise_rms_deg", deg(r.noise_rms_rad)},
      {"runs", std::move(names)},
  };
}

std::string diagnosis_summary(const DiagnosisReport& r) {
  const std::string before = format("%.3g°", deg(r.heldout_rms_before_rad));
  if (!r.significant_gap) {
    return "no significant gap: held-out swing error " + before + " is at the sensor noise (" +
           format("%.3g°", deg(r.noise_rms_rad)) + ")";
  }
  std::string s = "gap lies in " + where_text(r.nominal.where());
  if (r.selected.empty()) {
    return s + "; no library effect explains it: held-out swing error " + before +
           " (unexplained 100 %)";
  }
  s += "; cause: ";
  for (std::size_t i = 0; i < r.selected.size(); ++i) {
    const CandidateScore& c = r.selected[i];
    s += (i ? " + " : "") + std::string(effect_name(c.candidate.effect)) + " (" + params_text(c) + ")";
  }
  s += "; held-out swing error " + before + " → " + format("%.3g°", deg(r.heldout_rms_after_rad)) +
       " (" + format("%+.0f", -r.heldout_shrink_pct) + " %, " +
       std::to_string(r.heldout_runs.size()) + " held-out runs)";
  if (r.unexplained) {
    s += "; unexplained: " + format("%.0f", r.unexplained_pct) +
         " % of the gap above the noise remains, in " + where_text(r.unexplained_where) +
         ", beyond what these effects can be";
    if (r.free_swing_mode_missing) {
      s += "; after the commands end the swing keeps " +
           format("%.3g°", deg(r.free_swing_off_mode_rad)) +
           " RMS of a motion the model's pendulum does not have (noise " +
           format("%.3g°", deg(r.noise_rms_rad)) + ")";
    }
    if (r.tip_compliance_missing) {
      s += "; during the motion the cable's top lags the boom tip (" +
           format("%.3g", r.tip_compliance_s2[0]) + " s² slew, " +
           format("%.3g", r.tip_compliance_s2[1]) + " s² luff, " +
           format("%.3g°", deg(r.tip_compliance_swing_rad)) +
           " of swing): a mode the model's payload lacks";
    }
  } else if (r.unexplained_pct >= 20.0) {
    s += "; " + format("%.0f", r.unexplained_pct) + " % of the gap above the noise remains, in " +
         where_text(r.calibrated.where());
  }
  return s;
}

}  // namespace swingfree::api
