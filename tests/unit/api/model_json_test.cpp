#include "swingfree/api/model_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "expect_input_error.hpp"
#include "swingfree/api/json_reader.hpp"

namespace swingfree::api {
namespace {

using nlohmann::json;

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// Every numeric field of a model, listed by hand (independent of the api's field tables).
std::vector<double> all_fields(const CraneModel& m) {
  const CraneGeometry& g = m.geometry;
  std::vector<double> v = {g.boom_length_m, g.pivot_offset_m, g.drum_radius_m, g.cable_length_m,
                           g.gravity_mps2};
  for (const ServoParams& p : m.actuators.servo) {
    v.insert(v.end(), {p.kf_V_s_per_rad, p.kp_V_s_per_rad, p.ki_V_per_rad, p.v_min_V, p.v_max_V,
                       p.v_deadzone_V, p.v_bias_V, p.km_rad_per_V_s, p.tau_s, p.gear_ratio});
  }
  const Effects& e = m.effects;
  v.insert(v.end(), {e.initial_swing_tangential_rad, e.initial_swing_radial_rad, e.wind_x_mps2,
                     e.wind_y_mps2, e.swing_damping_per_s});
  return v;
}

// The paper-servo model JSON with every field spelled out, Table 2 as printed (also used by
// tests/cli).
std::string fixture_text() {
  std::ifstream in(SWINGFREE_API_FIXTURES "/paper_servo_model.json");
  EXPECT_TRUE(in) << "fixture missing";
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// The Table 2 servo of issue 2's model JSON, converted here from per-degree to per-radian units.
void expect_servo(const ServoParams& p, double kf, double kp, double ki, double v_min,
                  double v_max, double v_dz, double v_bias, double km, double gear) {
  EXPECT_NEAR(p.kf_V_s_per_rad, kf / kRadPerDeg, 1e-12);
  EXPECT_NEAR(p.kp_V_s_per_rad, kp / kRadPerDeg, 1e-12);
  EXPECT_NEAR(p.ki_V_per_rad, ki / kRadPerDeg, 1e-12);
  EXPECT_EQ(p.v_min_V, v_min);
  EXPECT_EQ(p.v_max_V, v_max);
  EXPECT_EQ(p.v_deadzone_V, v_dz);
  EXPECT_EQ(p.v_bias_V, v_bias);
  EXPECT_NEAR(p.km_rad_per_V_s, km * kRadPerDeg, 1e-12);
  EXPECT_EQ(p.tau_s, 0.01);
  EXPECT_EQ(p.gear_ratio, gear);
}

TEST(ModelJson, EmptyObjectIsThePaperServoModel) {
  const CraneModel m = model_from_text("{}");
  EXPECT_EQ(m.actuators.model, ActuatorModel::servo);
  EXPECT_EQ(m.geometry.boom_length_m, 2.37);
  EXPECT_EQ(m.geometry.pivot_offset_m, 0.0);
  EXPECT_EQ(m.geometry.drum_radius_m, 0.017);
  EXPECT_EQ(m.geometry.cable_length_m, 1.0);
  EXPECT_EQ(m.geometry.gravity_mps2, 9.81);
  expect_servo(m.actuators.of(Axis::slew), 0.0053, 0.05, 0.005, -10, 10, 0.35, -0.33, 145, 100);
  expect_servo(m.actuators.of(Axis::luff), 0.0056, 0.02, 0.025, -11.3, 11.3, 0, -1.85, 143, 100);
  expect_servo(m.actuators.of(Axis::hoist), 0.0050, 0.02, 0.025, -10, 11, 0, 0.50, 177, 10);
  const std::vector<double> fields = all_fields(m);
  for (std::size_t i = fields.size() - 5; i < fields.size(); ++i) {
    EXPECT_EQ(fields[i], 0.0) << "effects are off by default";
  }
}

TEST(ModelJson, IssueExampleWithEveryFieldEqualsTheDefaults) {
  const CraneModel m = model_from_text(fixture_text());
  // Bit for bit: the reader converts Table 2's per-degree gains as the preset does.
  const std::vector<double> got = all_fields(m), want = all_fields(paper_servo_model());
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], want[i]) << "field " << i;
}

TEST(ModelJson, PresetsByNameAndAsBase) {
  EXPECT_EQ(preset_names(), (std::vector<std::string>{"paper-servo", "paper-ideal"}));
  EXPECT_EQ(model_from_json(json("paper-ideal")).actuators.model, ActuatorModel::ideal);
  EXPECT_EQ(model_from_json(json("paper-servo")).actuators.model, ActuatorModel::servo);
  const CraneModel m = model_from_text(R"({"preset": "paper-ideal", "geometry": {"cable_length": 1.5}})");
  EXPECT_EQ(m.actuators.model, ActuatorModel::ideal);
  EXPECT_EQ(m.geometry.cable_length_m, 1.5);
  EXPECT_EQ(m.geometry.boom_length_m, 2.37);
  EXPECT_EQ(model_from_text(R"({"preset": "paper-ideal", "actuators": {"model": "servo"}})")
                .actuators.model,
            ActuatorModel::servo);
  EXPECT_INPUT_ERROR(model_from_json(json("paper"), "model"), "invalid_value", "model",
                     "unknown preset \"paper\" (presets: paper-servo, paper-ideal)");
  EXPECT_INPUT_ERROR(model_from_text(R"({"preset": "x"})"), "invalid_value", "preset",
                     "unknown preset");
}

TEST(ModelJson, EffectsInUserUnits) {
  const CraneModel m = model_from_text(R"({"effects": {"initial_swing": {"tangential": 2,
      "radial": -3}, "wind": {"x": 0.1, "y": -0.2}, "swing_damping": {"rate": 0.05}}})");
  EXPECT_NEAR(m.effects.initial_swing_tangential_rad, 2 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(m.effects.initial_swing_radial_rad, -3 * kRadPerDeg, 1e-15);
  EXPECT_EQ(m.effects.wind_x_mps2, 0.1);
  EXPECT_EQ(m.effects.wind_y_mps2, -0.2);
  EXPECT_EQ(m.effects.swing_damping_per_s, 0.05);
  // A partial effect leaves its other fields at zero.
  EXPECT_EQ(model_from_text(R"({"effects": {"wind": {"y": 1}}})").effects.wind_x_mps2, 0.0);
}

TEST(ModelJson, UnknownFieldAnywhereNamesItsPath) {
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometri": {}})"), "unknown_field", "geometri",
                     "known fields: preset, geometry, actuators, effects");
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"boom": 2}})"), "unknown_field",
                     "geometry.boom", "unknown field 'boom'");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"slew": {"kmm": 3}}})"), "unknown_field",
                     "actuators.slew.kmm", "unknown field 'kmm'");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"swing": {}}})"), "unknown_field",
                     "actuators.swing", "known fields: model, slew, luff, hoist");
  EXPECT_INPUT_ERROR(model_from_text(R"({"effects": {"wind": {"z": 1}}})"), "unknown_field",
                     "effects.wind.z", "known fields: x, y");
  EXPECT_INPUT_ERROR(model_from_text(R"({"effects": {"friction": {}}})"), "unknown_field",
                     "effects.friction", "initial_swing, wind, swing_damping");
  EXPECT_INPUT_ERROR(model_from_json(json::parse(R"({"geometry": {"x": 1}})"), "model"),
                     "unknown_field", "model.geometry.x", "unknown field 'x'");
}

TEST(ModelJson, WrongTypes) {
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"slew": {"km": "145"}}})"), "wrong_type",
                     "actuators.slew.km", "expected a number, got a string");
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": [1, 2]})"), "wrong_type", "geometry",
                     "expected an object, got an array");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"model": 1}})"), "wrong_type",
                     "actuators.model", "expected a string");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"model": "real"}})"), "invalid_value",
                     "actuators.model", "must be \"servo\" or \"ideal\", got \"real\"");
  EXPECT_INPUT_ERROR(model_from_text("42"), "wrong_type", "",
                     "expected a preset name or a model object, got a number");
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"gravity": true}})"), "wrong_type",
                     "geometry.gravity", "got a boolean");
}

TEST(ModelJson, NaNAndInfinity) {
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"gravity": NaN}})"), "invalid_json",
                     "geometry.gravity", "NaN and Infinity are not JSON numbers");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"luff": {"v_max": Infinity}}})"),
                     "invalid_json", "actuators.luff.v_max", "NaN and Infinity");
  // A document built in code can hold them: still refused, by the field reader.
  json doc = {{"geometry", {{"boom_length", std::numeric_limits<double>::quiet_NaN()}}}};
  EXPECT_INPUT_ERROR(model_from_json(doc), "not_finite", "geometry.boom_length", "finite");
}

TEST(ModelJson, OutOfRange) {
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"boom_length": 0}})"), "out_of_range",
                     "geometry.boom_length", "must be > 0 m, got 0 m");
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"cable_length": -1}})"), "out_of_range",
                     "geometry.cable_length", "must be > 0 m");
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"drum_radius": 0}})"), "out_of_range",
                     "geometry.drum_radius", "must be > 0 m");
  EXPECT_INPUT_ERROR(model_from_text(R"({"geometry": {"gravity": 0}})"), "out_of_range",
                     "geometry.gravity", "must be > 0 m/s^2");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"slew": {"tau": 0}}})"), "out_of_range",
                     "actuators.slew.tau", "must be > 0 s, got 0 s");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"hoist": {"gear_ratio": -10}}})"),
                     "out_of_range", "actuators.hoist.gear_ratio", "must be > 0, got -10");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"luff": {"km": 0}}})"), "out_of_range",
                     "actuators.luff.km", "must be > 0 (deg/s)/V");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"slew": {"v_deadzone": -0.1}}})"),
                     "out_of_range", "actuators.slew.v_deadzone", "must be >= 0 V");
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"slew": {"v_min": 5, "v_max": 5}}})"),
                     "out_of_range", "actuators.slew.v_max",
                     "must be greater than v_min (5 V), got 5");
  EXPECT_INPUT_ERROR(model_from_text(R"({"effects": {"initial_swing": {"radial": 90}}})"),
                     "out_of_range", "effects.initial_swing.radial", "must be in (-90, 90) deg");
  EXPECT_INPUT_ERROR(model_from_text(R"({"effects": {"swing_damping": {"rate": -1}}})"),
                     "out_of_range", "effects.swing_damping.rate", "must be >= 0 1/s");
}

TEST(ModelJson, ServoWithoutRestStateNamesItsBias) {
  // The luff bias of -12 V needs ki*e = +12 V, beyond v_max = 11.3 V.
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"luff": {"v_bias": -12}}})"),
                     "out_of_range", "actuators.luff.v_bias", "no rest state");
  // Without an integral path a bias beyond the dead-zone cannot be held either.
  EXPECT_INPUT_ERROR(model_from_text(R"({"actuators": {"hoist": {"ki": 0}}})"), "out_of_range",
                     "actuators.hoist.v_bias", "no rest state");
  // Inside the dead-zone no integral path is needed.
  EXPECT_NO_THROW(model_from_text(R"({"actuators": {"slew": {"ki": 0, "v_bias": 0.3}}})"));
}

TEST(ModelJson, RoundTripOfRandomModels) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> scale(0.5, 1.5), signed_unit(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    CraneModel m = trial % 2 ? paper_ideal_model() : paper_servo_model();
    CraneGeometry& g = m.geometry;
    g.boom_length_m *= scale(rng);
    g.pivot_offset_m = 0.3 * signed_unit(rng);
    g.drum_radius_m *= scale(rng);
    g.cable_length_m *= scale(rng);
    g.gravity_mps2 *= scale(rng);
    for (ServoParams& p : m.actuators.servo) {
      for (double* v : {&p.kf_V_s_per_rad, &p.kp_V_s_per_rad, &p.ki_V_per_rad, &p.v_min_V,
                        &p.v_max_V, &p.v_deadzone_V, &p.v_bias_V, &p.km_rad_per_V_s, &p.tau_s,
                        &p.gear_ratio}) {
        *v *= scale(rng);
      }
    }
    if (trial % 3 == 0) {
      m.effects.initial_swing_tangential_rad = 0.5 * signed_unit(rng);
      m.effects.wind_y_mps2 = signed_unit(rng);
      m.effects.swing_damping_per_s = 0.1 * scale(rng);
    }
    const json text_form = json::parse(model_to_json(m).dump());
    const CraneModel back = model_from_json(text_form);
    EXPECT_EQ(back.actuators.model, m.actuators.model);
    const std::vector<double> a = all_fields(m), b = all_fields(back);
    // Values computed in core units: the nearest user value reads back within one unit in the
    // last place (the conversion rounds once each way).
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double mag = std::abs(a[i]);
      const double ulp = std::nextafter(mag, std::numeric_limits<double>::infinity()) - mag;
      EXPECT_LE(std::abs(b[i] - a[i]), ulp) << "trial " << trial << " field " << i;
    }
  }
}

// The presets' JSON lists the seed paper's Table 2 and Table 1 as printed: every number equals the
// fixture's decimal exactly (not a unit round trip of it such as 0.024999999999999998), and it
// reads back to the preset's own bits.
TEST(ModelJson, PresetsReadBackAsTheTablesPrintThem) {
  json table = json::parse(fixture_text());
  for (const std::string& name : preset_names()) {
    const CraneModel preset = preset_model(name);
    table["actuators"]["model"] = name == "paper-ideal" ? "ideal" : "servo";
    const json j = model_to_json(preset);
    EXPECT_EQ(j, table) << name << ": " << j.dump();
    const std::string text = j.dump();
    EXPECT_NE(text.find("\"ki\":0.025,"), std::string::npos) << text;
    EXPECT_NE(text.find("\"kf\":0.0053,"), std::string::npos) << text;
    const std::vector<double> back = all_fields(model_from_json(j)), want = all_fields(preset);
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(back[i], want[i]) << name << " " << i;
  }
}

// A value typed with up to 15 significant digits is written back as typed, and the model read
// again has the same bits whatever the digits; per-degree gains, degrees and deg/s alike. (With
// 16 or 17 digits two decimals can convert to one core value; the shorter one is written.)
TEST(ModelJson, TypedDecimalsAreWrittenAsTyped) {
  std::mt19937 rng(20240612);
  std::uniform_real_distribution<double> scale(0.5, 1.5);
  const json table = json::parse(fixture_text());
  const char* kServoKeys[] = {"kf", "kp", "ki", "v_min", "v_max", "v_deadzone", "v_bias", "km",
                              "tau", "gear_ratio"};
  for (int trial = 0; trial < 170; ++trial) {
    const int digits = 1 + trial % 17;
    const auto typed = [&](double v) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.*g", digits, v * scale(rng));
      return json::parse(buf);
    };
    json in = table;
    for (const char* axis : {"slew", "luff", "hoist"}) {
      for (const char* key : kServoKeys) {
        in["actuators"][axis][key] = typed(table["actuators"][axis][key].get<double>());
      }
    }
    in["geometry"]["boom_length"] = typed(2.37);
    in["effects"] = {{"initial_swing", {{"tangential", typed(3.0)}, {"radial", typed(-2.0)}}},
                     {"drive", {{"slew", {{"rate_max", typed(13.0)}, {"backlash", typed(0.2)},
                                         {"coulomb_friction", typed(0.6)},
                                         {"coulomb_friction_width", typed(40.0)}}},
                                {"hoist", {{"rate_bias", typed(0.004)}}}}}};
    const CraneModel m = model_from_json(in);
    json out = model_to_json(m);
    if (digits <= 15) {
      EXPECT_EQ(out, in) << "digits " << digits << "\n in: " << in.dump()
                         << "\nout: " << out.dump();
    }
    const CraneModel again = model_from_json(out);
    const std::vector<double> a = all_fields(m), b = all_fields(again);
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(b[i], a[i]) << "digits " << digits;
    EXPECT_EQ(again.effects.of(Axis::slew).rate_max, m.effects.of(Axis::slew).rate_max);
    EXPECT_EQ(again.effects.of(Axis::slew).backlash, m.effects.of(Axis::slew).backlash);
    EXPECT_EQ(again.effects.of(Axis::slew).coulomb_friction_width_rad_s,
              m.effects.of(Axis::slew).coulomb_friction_width_rad_s);
    EXPECT_EQ(again.effects.of(Axis::hoist).rate_bias, m.effects.of(Axis::hoist).rate_bias);
  }
}

TEST(ModelJson, ToJsonIsInUserUnitsAndListsOnlyActiveEffects) {
  const json j = model_to_json(paper_servo_model());
  EXPECT_EQ(j["actuators"]["slew"]["kf"].get<double>(), 0.0053);
  EXPECT_EQ(j["actuators"]["luff"]["km"].get<double>(), 143);
  EXPECT_EQ(j["actuators"]["hoist"]["gear_ratio"], 10);
  EXPECT_EQ(j["actuators"]["model"], "servo");
  EXPECT_EQ(j["effects"], json::object());
  CraneModel m = paper_ideal_model();
  m.effects.wind_x_mps2 = 0.25;
  const json k = model_to_json(m);
  EXPECT_EQ(k["actuators"]["model"], "ideal");
  EXPECT_EQ(k["effects"], json::parse(R"({"wind": {"x": 0.25, "y": 0.0}})"));
}

}  // namespace
}  // namespace swingfree::api
