#include "swingfree/api/model_json.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>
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
  // Issue 2's model JSON, every field spelled out (also used by tests/cli).
  std::ifstream in(SWINGFREE_API_FIXTURES "/paper_servo_model.json");
  ASSERT_TRUE(in) << "fixture missing";
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const CraneModel m = model_from_text(text);
  const std::vector<double> got = all_fields(m), want = all_fields(paper_servo_model());
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12 * std::abs(want[i]));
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
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_NEAR(b[i], a[i], 1e-12 * std::abs(a[i])) << "trial " << trial << " field " << i;
    }
  }
}

TEST(ModelJson, ToJsonIsInUserUnitsAndListsOnlyActiveEffects) {
  const json j = model_to_json(paper_servo_model());
  EXPECT_NEAR(j["actuators"]["slew"]["kf"].get<double>(), 0.0053, 1e-15);
  EXPECT_NEAR(j["actuators"]["luff"]["km"].get<double>(), 143, 1e-12);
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
