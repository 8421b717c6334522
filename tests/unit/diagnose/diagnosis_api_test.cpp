// The diagnosis at the wire: measured runs from run-log CSVs (and their bad-input errors), the
// effect library in the model JSON, and the report JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../api/expect_input_error.hpp"
#include "swingfree/api/diagnosis_json.hpp"
#include "swingfree/api/diagnosis_runs.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/sim/units.hpp"
#include "synthetic_runs.hpp"

namespace swingfree {
namespace {

namespace code = api::error_code;

std::string run_log_text(const CraneModel& model, unsigned seed) {
  testing::SyntheticSpec spec;
  spec.runs = 1;
  spec.seed = seed;
  const testing::SyntheticManeuver m = testing::synthetic_maneuvers(spec).front();
  SimulationOptions options;
  options.duration_s = m.duration_s;
  // The commands as the log records them (read at the rows, linear between), so that the run
  // simulated again from its log is the run that was logged.
  JointCommands logged;
  const int rows = static_cast<int>(std::floor(m.duration_s * options.sample_hz + 1e-9)) + 1;
  for (int a = 0; a < kAxisCount; ++a) {
    std::vector<double> t, r;
    for (int k = 0; k < rows; ++k) {
      t.push_back(k / options.sample_hz);
      r.push_back(m.commands.axis[a].rate_at(t.back()));
    }
    logged.axis[a] = RateProfile(t, r);
  }
  const RunLog log = simulate_run(model, logged, m.start, options);
  std::ostringstream out;
  api::write_run_log_csv(out, log.samples);
  return out.str();
}

TEST(MeasuredRunFromCsv, CarriesCommandsStartJointsAndSwingInCoreUnits) {
  const CraneModel model = paper_servo_model();
  std::istringstream in(run_log_text(model, 3));
  const MeasuredRun run = api::read_measured_run(in, "r.csv");
  EXPECT_EQ(run.name, "r.csv");
  EXPECT_NEAR(run.sample_hz, 100.0, 1e-6);
  EXPECT_DOUBLE_EQ(run.start.slew_rad, run.joint[0][0]);
  // The run simulated again from its own log reproduces its logged swing (9-digit CSV rounding).
  const RunSignals s = simulate_signals(model, run);
  ASSERT_TRUE(s.completed);
  for (std::size_t k = 0; k < run.size(); k += 50) {
    EXPECT_NEAR(s.swing_tangential_rad[k], run.swing_tangential_rad[k], deg_to_rad(1e-4));
  }
}

TEST(MeasuredRunFromCsv, RejectsNonUniformSamplingNamingTheLine) {
  std::istringstream in(
      "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,swing_radial\n"
      "0,1,0,0,0,45,1,0,0\n0.01,1,0,0,0,45,1,0,0\n0.02,1,0,0,0,45,1,0,0\n"
      "0.05,1,0,0,0,45,1,0,0\n");
  EXPECT_INPUT_ERROR(api::read_measured_run(in, "r"), code::invalid_csv, "line 5, column t",
                     "sampled uniformly");
}

TEST(MeasuredRunFromCsv, RejectsARunOfTwoRowsAndMissingColumns) {
  std::istringstream two(
      "t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate,slew,luff,hoist,swing_tangential,swing_radial\n"
      "0,1,0,0,0,45,1,0,0\n0.01,1,0,0,0,45,1,0,0\n");
  EXPECT_INPUT_ERROR(api::read_measured_run(two, "r"), code::invalid_csv, "", "at least 3 rows");
  std::istringstream missing("t,cmd_slew_rate,cmd_luff_rate,cmd_hoist_rate\n0,1,0,0\n");
  EXPECT_THROW(api::read_measured_run(missing, "r"), api::InputError);
}

TEST(CheckDiagnosisInput, NamesTheRunThatCannotBeDiagnosed) {
  testing::SyntheticSpec spec;
  spec.runs = 2;
  std::vector<MeasuredRun> runs = testing::synthetic_runs(paper_servo_model(), spec);
  EXPECT_INPUT_ERROR(api::check_diagnosis_input({runs[0]}, {}), code::invalid_value, "runs",
                     "at least two runs");
  runs[1].commands = JointCommands{};
  EXPECT_INPUT_ERROR(api::check_diagnosis_input(runs, {}), code::invalid_value, "runs[1]",
                     "no command");
}

TEST(EffectsJson, CarriesTheWholeLibraryThroughAModelRoundTrip) {
  CraneModel m = paper_servo_model();
  m.effects.aero_drag_per_m = 1.5;
  m.effects.cable_length_offset_m = -0.1;
  m.effects.sensor_offset_tangential_rad = deg_to_rad(0.5);
  m.effects.sensor_delay_s = 0.12;
  AxisEffects& slew = m.effects.of(Axis::slew);
  slew.transport_delay_s = 0.1;
  slew.rate_max = deg_to_rad(9.0);
  slew.rate_min = deg_to_rad(-8.0);
  slew.backlash = deg_to_rad(1.0);
  slew.scale = 1.05;
  m.effects.of(Axis::hoist).deadband = 0.002;  // m/s
  const nlohmann::json j = api::model_to_json(m);
  EXPECT_DOUBLE_EQ(j["effects"]["drive"]["slew"]["rate_max"].get<double>(), 9.0);
  EXPECT_DOUBLE_EQ(j["effects"]["drive"]["hoist"]["deadband"].get<double>(), 0.002);
  EXPECT_FALSE(j["effects"]["drive"].contains("luff"));  // exact chain: not written
  const CraneModel back = api::model_from_json(j);
  EXPECT_NEAR(back.effects.of(Axis::slew).rate_min, slew.rate_min, 1e-15);
  EXPECT_NEAR(back.effects.of(Axis::slew).backlash, slew.backlash, 1e-15);
  EXPECT_DOUBLE_EQ(back.effects.of(Axis::slew).scale, 1.05);
  EXPECT_DOUBLE_EQ(back.effects.of(Axis::luff).rate_max, AxisEffects::kNoRateLimit);
  EXPECT_DOUBLE_EQ(back.effects.sensor_delay_s, 0.12);
  EXPECT_DOUBLE_EQ(back.effects.aero_drag_per_m, 1.5);
  EXPECT_INPUT_ERROR(api::model_from_text(R"({"effects": {"drive": {"slew": {"scale": 0}}}})"),
                     code::out_of_range, "effects.drive.slew.scale", "> 0");
  EXPECT_INPUT_ERROR(api::model_from_text(R"({"effects": {"drive": {"swing": {}}}})"),
                     code::unknown_field, "effects.drive.swing", "unknown field");
}

TEST(ReportJson, HasWhereLocalizationCandidatesAndVerdictInUserUnits) {
  const CraneModel nominal = paper_servo_model();
  CraneModel truth = nominal;
  truth.effects.sensor_offset_radial_rad = deg_to_rad(1.0);
  testing::SyntheticSpec spec;
  spec.runs = 3;
  spec.seed = 61;
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(truth, spec);
  DiagnosisOptions options;
  options.max_effects = 1;
  const DiagnosisReport r = diagnose(nominal, runs, options);
  const nlohmann::json j = api::diagnosis_report_json(r, runs);
  EXPECT_EQ(j["where"]["stage"], "sensor");
  EXPECT_EQ(j["localization"].size(), 28u);  // 3 actuator + 2 payload + 2 sensor channels x 4
  ASSERT_FALSE(j["candidates"].empty());
  const nlohmann::json& best = j["candidates"][0];
  EXPECT_EQ(best["effect"], "sensor_offset");
  EXPECT_EQ(best["stage"], "sensor");
  EXPECT_TRUE(best["axis"].is_null());
  EXPECT_NEAR(best["params"]["sensor_offset_radial_deg"].get<double>(), 1.0, 0.02);
  EXPECT_GT(best["heldout_rms_before_deg"].get<double>(), best["heldout_rms_after_deg"].get<double>());
  EXPECT_EQ(j["verdict"]["effects"], nlohmann::json::array({"sensor_offset"}));
  EXPECT_GE(j["verdict"]["heldout_shrink_pct"].get<double>(), 80.0);
  EXPECT_EQ(j["heldout"]["mode"], "leave_one_run_out");
  EXPECT_EQ(j["runs"].size(), 3u);
  const std::string summary = api::diagnosis_summary(r);
  EXPECT_NE(summary.find("gap lies in the sensor (swing_radial)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("sensor_offset_radial ≈ 1°"), std::string::npos) << summary;
}

}  // namespace
}  // namespace swingfree
