// The optimizer's request JSON (parsing, defaults, canonical form, errors) and result JSON.
#include "swingfree/api/maneuver_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "expect_input_error.hpp"
#include "swingfree/api/json_reader.hpp"
#include "swingfree/api/maneuver_result_json.hpp"
#include "swingfree/api/model_json.hpp"
#include "swingfree/plan/reference_duration.hpp"

namespace swingfree::api {
namespace {

using nlohmann::json;
namespace code = error_code;

const json kPaperStart = {{"slew", 0}, {"luff", 65}, {"hoist", 1.0}};
const json kPaperEnd = {{"slew", 40}, {"luff", 35}, {"hoist", 1.0}};

json paper_body() { return {{"start", kPaperStart}, {"end", kPaperEnd}}; }

std::string canonical_dump(const json& body) {
  return maneuver_request_to_json(parse_maneuver_request(body)).dump();
}

json fixture_model() {
  std::ifstream in(std::string(SWINGFREE_API_FIXTURES) + "/paper_servo_model.json");
  return parse_json_text(std::string(std::istreambuf_iterator<char>(in), {}));
}

// Every number in a JSON document, recursively.
void collect_numbers(const json& v, std::vector<double>& out) {
  if (v.is_number()) out.push_back(v.get<double>());
  if (v.is_structured()) {
    for (const json& item : v) collect_numbers(item, out);
  }
}

TEST(ManeuverRequestJson, OmittedFieldsTakeTheCoreDefaults) {
  const ManeuverRequest r = parse_maneuver_request(paper_body());
  const ManeuverRequest defaults;
  EXPECT_EQ(r.objective, defaults.objective);
  EXPECT_EQ(r.saturation, defaults.saturation);
  EXPECT_EQ(r.max_duration_s, defaults.max_duration_s);
  EXPECT_EQ(r.residual_tolerance_pct, defaults.residual_tolerance_pct);
  EXPECT_NEAR(r.position_tolerance_rad, defaults.position_tolerance_rad, 1e-15);
  EXPECT_EQ(r.cable_tolerance_m, defaults.cable_tolerance_m);
  EXPECT_FALSE(r.robust_cable_m.has_value());
  EXPECT_EQ(r.sample_hz, defaults.sample_hz);
  // The preset, to the canonical form's 12 significant digits.
  std::vector<double> parsed, preset;
  collect_numbers(model_to_json(r.model), parsed);
  collect_numbers(model_to_json(paper_servo_model()), preset);
  ASSERT_EQ(parsed.size(), preset.size());
  for (std::size_t i = 0; i < parsed.size(); ++i) {
    EXPECT_NEAR(parsed[i], preset[i], 1e-12 * std::abs(preset[i])) << "model number " << i;
  }
}

TEST(ManeuverRequestJson, IssueExampleConvertsToCoreUnits) {
  json body = paper_body();
  body["model"] = "paper-ideal";
  body["objective"] = "min_time";
  body["options"] = {{"saturation", "avoid"},        {"max_duration", 5.5},
                     {"residual_tolerance_pct", 0.5}, {"position_tolerance_deg", 0.2},
                     {"cable_tolerance_m", 0.004},    {"robust_cable_length", {0.9, 1.1}},
                     {"sample_hz", 200}};
  const ManeuverRequest r = parse_maneuver_request(body);
  EXPECT_NEAR(r.end.slew_rad, 40.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(r.start.luff_rad, 65.0 * kPi / 180.0, 1e-15);
  EXPECT_EQ(r.end.cable_m, 1.0);
  EXPECT_EQ(r.model.actuators.model, ActuatorModel::ideal);
  EXPECT_EQ(r.objective, Objective::min_time);
  EXPECT_EQ(r.saturation, Saturation::avoid);
  EXPECT_EQ(r.max_duration_s, 5.5);
  EXPECT_EQ(r.residual_tolerance_pct, 0.5);
  EXPECT_NEAR(r.position_tolerance_rad, 0.2 * kPi / 180.0, 1e-15);
  EXPECT_EQ(r.cable_tolerance_m, 0.004);
  ASSERT_TRUE(r.robust_cable_m.has_value());
  EXPECT_EQ(r.robust_cable_m->lo_m, 0.9);
  EXPECT_EQ(r.robust_cable_m->hi_m, 1.1);
  EXPECT_EQ(r.sample_hz, 200.0);
}

TEST(ManeuverRequestJson, SamePhysicsGivesByteIdenticalCanonicalForm) {
  const std::string reference = canonical_dump(paper_body());
  std::vector<json> same;
  // The model as a preset, as a preset-based object, fully spelled out, and as model_to_json.
  for (const json& model : {json("paper-servo"), json{{"preset", "paper-servo"}}, fixture_model(),
                            model_to_json(paper_servo_model()), json::object()}) {
    json b = paper_body();
    b["model"] = model;
    same.push_back(b);
  }
  // Every default spelled out, integers as floats, keys in another order.
  same.push_back(json::parse(R"({"options": {"sample_hz": 100.0, "robust_cable_length": null,
      "cable_tolerance_m": 0.002, "position_tolerance_deg": 0.1, "residual_tolerance_pct": 1,
      "max_duration": null, "basis": null, "saturation": "allowed"},
      "objective": "min_time",
      "end": {"hoist": 1, "luff": 35.0, "slew": 40.0}, "start": {"luff": 65.0, "slew": 0.0,
      "hoist": 1.0}})"));
  // The objective's own basis asked for by null.
  json null_basis = paper_body();
  null_basis["options"] = {{"basis", nullptr}};
  same.push_back(null_basis);
  // Below the quantization grid: 0.01 deg and 1 mm.
  json jitter = paper_body();
  jitter["start"] = {{"slew", 0.0049}, {"luff", 64.9951}, {"hoist", 1.0004}};
  jitter["end"] = {{"slew", 39.996}, {"luff", 35.004}, {"hoist", 0.9996}};
  same.push_back(jitter);
  for (const json& b : same) EXPECT_EQ(canonical_dump(b), reference) << b.dump();
}

TEST(ManeuverRequestJson, EveryParameterChangeChangesTheCanonicalForm) {
  const std::string reference = canonical_dump(paper_body());
  std::vector<json> changed;
  for (const char* side : {"start", "end"}) {
    for (const char* axis : {"slew", "luff", "hoist"}) {
      json b = paper_body();
      b[side][axis] = b[side][axis].get<double>() + (std::string(axis) == "hoist" ? 0.001 : 0.01);
      changed.push_back(b);
    }
  }
  for (const auto& [key, value] :
       std::vector<std::pair<std::string, json>>{{"saturation", "avoid"},
                                                 {"max_duration", 4.71},
                                                 {"basis", "bang_coast_bang"},
                                                 {"basis", "shaped_step"},
                                                 {"basis", "piecewise_linear"},
                                                 {"residual_tolerance_pct", 1.01},
                                                 {"position_tolerance_deg", 0.11},
                                                 {"cable_tolerance_m", 0.0021},
                                                 {"robust_cable_length", {0.9, 1.1}},
                                                 {"sample_hz", 101}}) {
    json b = paper_body();
    b["options"][key] = value;
    changed.push_back(b);
  }
  json objective = paper_body();
  objective["objective"] = "residual";
  changed.push_back(objective);
  // Every number of the resolved model, nudged by one part in a million (zeros by 1e-3).
  const json model = model_to_json(paper_servo_model());
  for (const auto& [group, fields] : model.items()) {
    for (const auto& [name, value] : fields.items()) {
      std::vector<std::pair<std::string, json>> leaves;
      if (value.is_object()) {
        for (const auto& [servo_field, v] : value.items()) leaves.push_back({servo_field, v});
      } else {
        leaves.push_back({"", value});
      }
      for (const auto& [leaf, v] : leaves) {
        if (!v.is_number()) continue;
        const double x = v.get<double>();
        json m = model;
        json& target = leaf.empty() ? m[group][name] : m[group][name][leaf];
        target = x == 0.0 ? 1e-3 : x * (1.0 + 1e-6);
        json b = paper_body();
        b["model"] = m;
        changed.push_back(b);
      }
    }
  }
  json wind = paper_body();
  wind["model"] = {{"effects", {{"wind", {{"x", 0.01}}}}}};
  changed.push_back(wind);
  ASSERT_GT(changed.size(), 40u);
  for (const json& b : changed) {
    EXPECT_NE(canonical_dump(b), reference) << b.dump();
  }
}

TEST(ManeuverRequestJson, CanonicalFormIsAFixedPointOverSeededRandomRequests) {
  std::mt19937 rng(20260612);
  std::uniform_real_distribution<double> slew(-180.0, 180.0), luff(5.0, 85.0), cable(0.3, 2.0),
      tolerance(0.01, 5.0), gain(0.5, 2.0);
  for (int i = 0; i < 200; ++i) {
    json model = model_to_json(paper_servo_model());
    model["geometry"]["boom_length"] = 2.37 * gain(rng);
    model["actuators"]["slew"]["kf"] = 0.0053 * gain(rng);
    const json body = {
        {"start", {{"slew", slew(rng)}, {"luff", luff(rng)}, {"hoist", cable(rng)}}},
        {"end", {{"slew", slew(rng)}, {"luff", luff(rng)}, {"hoist", cable(rng)}}},
        {"model", model},
        {"options",
         {{"max_duration", 30.0 + tolerance(rng)},
          {"residual_tolerance_pct", tolerance(rng)},
          {"position_tolerance_deg", tolerance(rng)},
          {"robust_cable_length", {2.0, 2.0 + cable(rng)}}}}};  // lo beyond any hoisting
    const ManeuverRequest once = parse_maneuver_request(body);
    const json canonical = maneuver_request_to_json(once);
    const ManeuverRequest twice = parse_maneuver_request(canonical);
    ASSERT_EQ(maneuver_request_to_json(twice).dump(), canonical.dump()) << "request " << i;
    // Reading the canonical form back gives exactly the request that was optimized.
    EXPECT_EQ(twice.start.slew_rad, once.start.slew_rad);
    EXPECT_EQ(twice.end.luff_rad, once.end.luff_rad);
    EXPECT_EQ(twice.position_tolerance_rad, once.position_tolerance_rad);
    EXPECT_EQ(twice.model.actuators.of(Axis::slew).kf_V_s_per_rad,
              once.model.actuators.of(Axis::slew).kf_V_s_per_rad);
    // Quantized to the grid, within half a step of what was asked.
    const double slew_deg = canonical["start"]["slew"].get<double>();
    EXPECT_NEAR(slew_deg, body["start"]["slew"].get<double>(), 0.005 + 1e-9);
    EXPECT_NEAR(slew_deg * 100.0, std::round(slew_deg * 100.0), 1e-6);
  }
}

TEST(ManeuverRequestJson, FieldErrorsNameThePath) {
  json b = paper_body();
  b["speed"] = 1;
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::unknown_field, "speed", "unknown field");
  b = paper_body();
  b.erase("end");
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::missing_field, "end", "missing");
  b = paper_body();
  b["start"]["luff"] = 95;
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range, "start.luff", "95 deg");
  b = paper_body();
  b["objective"] = "fastest";
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::invalid_value, "objective", "\"min_time\"");
  b = paper_body();
  b["objective"] = 3;
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::wrong_type, "objective", "a string");
  b = paper_body();
  b["options"] = {{"saturation", "sometimes"}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::invalid_value, "options.saturation",
                     "\"avoid\"");
  b = paper_body();
  b["options"] = {{"max_duraton", 5}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::unknown_field, "options.max_duraton",
                     "max_duration");
  b = paper_body();
  b["options"] = {{"residual_tolerance_pct", -1}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range,
                     "options.residual_tolerance_pct", "must be > 0 %, got -1 %");
  b = paper_body();
  b["options"] = {{"max_duration", 600}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range, "options.max_duration",
                     "in (0, 60] s");
  b = paper_body();
  b["options"] = {{"robust_cable_length", {0.9}}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::wrong_type, "options.robust_cable_length",
                     "[lo, hi]");
  b = paper_body();
  b["options"] = {{"robust_cable_length", {0.9, "long"}}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::wrong_type,
                     "options.robust_cable_length[1]", "number");
  b = paper_body();
  b["model"] = {{"actuators", {{"slew", {{"kmm", 145}}}}}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::unknown_field, "model.actuators.slew.kmm",
                     "kmm");
  b = paper_body();
  b["model"] = "paper";
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::invalid_value, "model", "unknown preset");
}

TEST(ManeuverRequestJson, CoreValidationBecomesAFieldError) {
  json b = paper_body();
  b["end"] = {{"slew", 0.004}, {"luff", 65}, {"hoist", 1.0}};  // equal to start on the grid
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::invalid_value, "end", "nothing to move");
  b = paper_body();
  b["options"] = {{"max_duration", 2.0}, {"saturation", "avoid"}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range, "options.max_duration",
                     "no maneuver exists");
  b = paper_body();
  b["options"] = {{"robust_cable_length", {1.1, 0.9}}, {"max_duration", 1.0}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range, "options.max_duration",
                     "also invalid: options.robust_cable_length");
  b = paper_body();
  b["options"] = {{"robust_cable_length", {1.1, 0.9}}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range, "options.robust_cable_length",
                     "0 < lo < hi");
  EXPECT_INPUT_ERROR(parse_maneuver_request_text("{\"start\": NaN}"), code::invalid_json, "start",
                     "invalid JSON");
}

TEST(ManeuverResultJson, CarriesPlanMetricsCommandsAndSolverInUserUnits) {
  json body = paper_body();
  body["model"] = "paper-ideal";
  body["objective"] = "residual";
  body["options"] = {{"max_duration", 4.7}};
  const ManeuverRequest r = parse_maneuver_request(body);
  OptimizerSettings quick;
  quick.global_samples = 4;
  quick.polished_starts = 1;
  quick.local_max_evaluations = 30;
  const ManeuverResult res = optimize(r, {}, quick);
  const json j = maneuver_result_to_json(r, res);

  EXPECT_EQ(j["request"], maneuver_request_to_json(r));
  std::vector<double> numbers;
  collect_numbers(j, numbers);
  for (double v : numbers) ASSERT_TRUE(std::isfinite(v));

  // The slew's basis parameters, and the duration as the latest tf.
  const json& slew = j["axes"]["slew"];
  const BangCoastBang& p = res.plan.of(Axis::slew).profile;
  EXPECT_EQ(slew["tf_s"].get<double>(), p.tf_s);
  EXPECT_NEAR(slew["commanded_distance_deg"].get<double>(), 40.0, 1e-9);  // residual: fixed
  EXPECT_NEAR(slew["peak_rate_deg_s"].get<double>(), p.peak_rate() * 180.0 / kPi, 1e-9);
  EXPECT_NEAR(slew["tp1_s"].get<double>() + slew["tp2_s"].get<double>() +
                  slew["coast_s"].get<double>(),
              p.tf_s, 1e-12);
  EXPECT_TRUE(j["axes"]["hoist"].is_null());  // the cable length does not change
  EXPECT_EQ(j["duration_s"].get<double>(),
            std::max(p.tf_s, res.plan.of(Axis::luff).profile.tf_s));

  // The command history in deg/s: its sum times the step is the slew distance (trapezoids).
  const json& c = j["commands"];
  const std::size_t n = c["t"].size();
  ASSERT_GT(n, 100u);
  EXPECT_EQ(c["slew_rate"].size(), n);
  EXPECT_EQ(c["hoist_rate"].size(), n);
  double slew_deg = 0.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    slew_deg += 0.5 * (c["slew_rate"][k].get<double>() + c["slew_rate"][k + 1].get<double>()) /
                c["sample_hz"].get<double>();
  }
  EXPECT_NEAR(slew_deg, 40.0, 0.05);
  EXPECT_EQ(c["slew_rate"][n - 1].get<double>(), 0.0);

  // Metrics on both models: ideal actuators never miss the target; both fractions in %.
  EXPECT_NEAR(j["metrics"]["model"]["final_joint_error"]["slew_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(j["metrics"]["servo"]["residual_fraction_tangential_pct"].get<double>(),
              res.metrics_servo.residual_fraction_tangential_pct, 1e-12);
  EXPECT_NEAR(j["metrics"]["servo"]["residual_amplitude_radial_deg"].get<double>(),
              res.metrics_servo.residual_amplitude_radial_rad * 180.0 / kPi, 1e-12);
  EXPECT_TRUE(j["robust"].is_null());
  EXPECT_EQ(j["solver"]["version"], kSolverVersion);
  EXPECT_EQ(j["solver"]["evaluations"].get<int>(), res.solver.evaluations);
  EXPECT_FALSE(j["solver"]["stop_reason"].get<std::string>().empty());
}

TEST(ManeuverResultJson, ShapedStepsCarryTheirLevelsFeasibilityAndYardstick) {
  // min_time over shaped steps, the optimizer's own time horizon.
  json body = paper_body();
  body["options"] = {{"basis", "shaped_step"}};
  const ManeuverRequest r = parse_maneuver_request(body);
  EXPECT_FALSE(r.max_duration_s.has_value());
  const ManeuverResult res = optimize(r);
  const json j = maneuver_result_to_json(r, res);
  EXPECT_TRUE(j["request"]["options"]["max_duration"].is_null());
  EXPECT_EQ(j["request"]["options"]["basis"], "shaped_step");
  const json& slew = j["axes"]["slew"];
  const ShapedStep& s = res.plan.of(Axis::slew).shaped;
  EXPECT_EQ(slew["basis"], "shaped_step");
  EXPECT_NEAR(slew["speed_deg_s"].get<double>(), rad_to_deg(s.speed), 1e-9);
  EXPECT_EQ(slew["first_level"].get<double>(), s.first_level);
  EXPECT_EQ(slew["last_s"].get<double>(), s.last_s);
  EXPECT_EQ(slew["tf_s"].get<double>(), s.tf_s());
  EXPECT_NEAR(slew["commanded_distance_deg"].get<double>(), rad_to_deg(s.distance), 1e-9);
  EXPECT_EQ(slew["requested_distance_deg"].get<double>(), 40.0);
  EXPECT_EQ(j["solver"]["feasible"], res.solver.feasible);
  EXPECT_TRUE(j["solver"]["violations"].is_array());
  EXPECT_EQ(j["solver"]["violations"].size(), res.solver.violations.size());
  EXPECT_NEAR(j["duration_yardstick_s"].get<double>(), duration_yardstick_s(r), 1e-12);
  EXPECT_EQ(j["reference_duration_s"].get<double>(), reference_duration_s(r));
}

TEST(ManeuverResultJson, PiecewiseLinearAxesCarryTheirKnots) {
  // Default options: min_time tries its families; on the paper case the pulses win.
  const ManeuverRequest r = parse_maneuver_request(paper_body());
  const ManeuverResult res = optimize(r);
  const json j = maneuver_result_to_json(r, res);
  EXPECT_TRUE(j["request"]["options"]["basis"].is_null());
  for (Axis a : {Axis::slew, Axis::luff}) {
    const json& axis = j["axes"][a == Axis::slew ? "slew" : "luff"];
    const RateProfile& knots = res.plan.of(a).knots;
    ASSERT_EQ(axis["basis"], "piecewise_linear");
    ASSERT_EQ(axis["knot_times_s"].size(), knots.knot_times_s().size());
    ASSERT_EQ(axis["knot_rates_deg_s"].size(), knots.knot_rates().size());
    double peak_deg_s = 0.0;
    for (std::size_t k = 0; k < knots.knot_rates().size(); ++k) {
      EXPECT_EQ(axis["knot_times_s"][k].get<double>(), knots.knot_times_s()[k]);
      EXPECT_NEAR(axis["knot_rates_deg_s"][k].get<double>(), rad_to_deg(knots.knot_rates()[k]),
                  1e-9);
      peak_deg_s = std::max(peak_deg_s, std::abs(axis["knot_rates_deg_s"][k].get<double>()));
    }
    EXPECT_EQ(axis["tf_s"].get<double>(), knots.end_time_s());
    EXPECT_NEAR(axis["peak_rate_deg_s"].get<double>(), peak_deg_s, 1e-9);
    // Ends at rest: the command history's last rate is zero.
    EXPECT_EQ(knots.knot_rates().back(), 0.0);
  }
  EXPECT_NEAR(j["axes"]["slew"]["commanded_distance_deg"].get<double>(),
              rad_to_deg(res.plan.of(Axis::slew).commanded_distance()), 1e-9);
}

TEST(ManeuverRequestJson, MaxDurationMayBeNullOrAbsentButNotOutOfRange) {
  json b = paper_body();
  b["options"] = {{"max_duration", nullptr}};
  EXPECT_FALSE(parse_maneuver_request(b).max_duration_s.has_value());
  b["options"] = {{"max_duration", 61}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::out_of_range, "options.max_duration",
                     "must be in (0, 60] s or null, got 61");
  b["options"] = {{"basis", "zero_vibration"}};
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::invalid_value, "options.basis",
                     "must be one of \"bang_coast_bang\", \"shaped_step\", \"piecewise_linear\"");
  b["options"] = {{"basis", "shaped_step"}};
  b["objective"] = "residual";
  EXPECT_INPUT_ERROR(parse_maneuver_request(b), code::invalid_value, "options.basis",
                     "bang_coast_bang only");
}

TEST(ManeuverResultJson, HoistStaysInMetresAndTheRobustWorstCaseIsReported) {
  json body = paper_body();
  body["end"]["hoist"] = 0.8;
  body["options"] = {{"robust_cable_length", {0.9, 1.1}}};
  const ManeuverRequest r = parse_maneuver_request(body);
  ManeuverResult res;
  AxisManeuver& hoist = res.plan.of(Axis::hoist);
  hoist.active = true;
  hoist.requested_distance = -0.2;
  hoist.profile = BangCoastBang{0.5, 0.5, 2.0, -0.21};
  res.robust = RobustSummary{{0.9, 1.0, 1.1}, 12.5, deg_to_rad(2.0)};
  res.commands.t_s = {0.0, 0.5};
  res.commands.slew_rate_rad_s = {0.0, deg_to_rad(10.0)};
  res.commands.luff_rate_rad_s = {0.0, 0.0};
  res.commands.hoist_rate_m_s = {0.0, -0.14};
  res.metrics_servo.peak_command_rate = {deg_to_rad(10.0), 0.0, 0.14};
  const json j = maneuver_result_to_json(r, res);

  const json& h = j["axes"]["hoist"];
  EXPECT_EQ(h["commanded_distance_m"].get<double>(), -0.21);
  EXPECT_EQ(h["requested_distance_m"].get<double>(), -0.2);
  EXPECT_NEAR(h["peak_rate_m_s"].get<double>(), -0.21 / 1.5, 1e-15);  // d / (tf - tp1/2 - tp2/2)
  EXPECT_EQ(j["commands"]["hoist_rate"][1].get<double>(), -0.14);
  EXPECT_NEAR(j["commands"]["slew_rate"][1].get<double>(), 10.0, 1e-12);
  EXPECT_NEAR(j["metrics"]["servo"]["peak_command_rate"]["slew_deg_s"].get<double>(), 10.0, 1e-12);
  EXPECT_EQ(j["metrics"]["servo"]["peak_command_rate"]["hoist_m_s"].get<double>(), 0.14);
  EXPECT_EQ(j["robust"]["cable_lengths_m"], json({0.9, 1.0, 1.1}));
  EXPECT_EQ(j["robust"]["worst_residual_fraction_pct"].get<double>(), 12.5);
  EXPECT_NEAR(j["robust"]["worst_residual_cost_deg_s"].get<double>(), 2.0, 1e-12);
  EXPECT_EQ(j["request"]["options"]["robust_cable_length"], json({0.9, 1.1}));
}

TEST(ManeuverResultJson, NonFiniteMetricsBecomeNull) {
  ManeuverMetrics m;
  m.settle_time_s = std::numeric_limits<double>::quiet_NaN();
  m.final_joint_error[0] = std::numeric_limits<double>::infinity();
  m.saturated[1] = true;
  const json j = maneuver_metrics_to_json(m);
  EXPECT_TRUE(j["settle_time_s"].is_null());
  EXPECT_TRUE(j["final_joint_error"]["slew_deg"].is_null());
  EXPECT_EQ(j["final_joint_error"]["hoist_m"].get<double>(), 0.0);
  EXPECT_TRUE(j["saturated"]["luff"].get<bool>());
  EXPECT_NO_THROW((void)j.dump());
}

}  // namespace
}  // namespace swingfree::api
