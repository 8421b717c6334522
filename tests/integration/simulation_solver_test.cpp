#include "swingfree/server/simulation_solver.hpp"

#include <gtest/gtest.h>

namespace swingfree::server {
namespace {

using nlohmann::json;

json request(double end_slew = 20.0) {
  return {{"start", {{"slew", 0.0}, {"luff", 45.0}, {"hoist", 1.0}}},
          {"end", {{"slew", end_slew}, {"luff", 40.0}, {"hoist", 1.0}}},
          {"model", "paper-ideal"}};
}

void expect_error(json body, const std::string& code, const std::string& path,
                  const std::string& message) {
  try {
    SimulationSolver().canonicalize(body);
    FAIL() << "accepted " << body.dump();
  } catch (const api::InputError& e) {
    EXPECT_EQ(e.code, code);
    EXPECT_EQ(e.path, path);
    EXPECT_EQ(e.message, message);
  }
}

TEST(SimulationSolver, CanonicalFormQuantizesAndFillsDefaults) {
  const SimulationSolver s;
  json a = request(20.0);
  json b = request(20.004);  // within the 0.01 deg quantum
  b["start"]["hoist"] = 1.0004;
  EXPECT_EQ(s.canonicalize(a).dump(), s.canonicalize(b).dump());
  EXPECT_NE(s.canonicalize(a).dump(), s.canonicalize(request(20.01)).dump());
  const json c = s.canonicalize(a);
  EXPECT_EQ(c["options"]["max_duration"], 5.0);
  EXPECT_EQ(c["options"]["sample_hz"], 100.0);
  // Default simulated span: max_duration + 4 periods of a 1 m pendulum, 2*pi*sqrt(1/9.81).
  EXPECT_NEAR(c["options"]["simulated_duration"].get<double>(), 5.0 + 8.0 * 3.14159265 / 3.1320919,
              1e-6);
  // The model is resolved: the same physics spelled differently gives the same canonical form,
  // one changed parameter a different one.
  json named = a, object = a, changed = a, absent = a;
  named["model"] = "paper-servo";
  object["model"] = {{"preset", "paper-servo"}};
  changed["model"] = {{"geometry", {{"boom_length", 2.38}}}};
  absent.erase("model");
  EXPECT_EQ(s.canonicalize(named).dump(), s.canonicalize(object).dump());
  EXPECT_EQ(s.canonicalize(named).dump(), s.canonicalize(absent).dump());
  EXPECT_NE(s.canonicalize(named).dump(), s.canonicalize(changed).dump());
  EXPECT_EQ(s.canonicalize(changed)["model"]["geometry"]["boom_length"], 2.38);
}

TEST(SimulationSolver, ErrorsNameTheField) {
  json r = request();
  r["start"]["luff"] = 95;
  expect_error(r, "out_of_range", "start.luff", "must be in (0, 90) deg, got 95 deg");
  r = request();
  r["start"]["hoist"] = "1.0";
  expect_error(r, "wrong_type", "start.hoist", "expected a number, got a string");
  r = request();
  r.erase("end");
  expect_error(r, "missing_field", "end", "missing field 'end'");
  r = request();
  r["options"] = {{"sample_rate", 10}};
  expect_error(r, "unknown_field", "options.sample_rate",
               "unknown field 'sample_rate' (known fields: max_duration, sample_hz, "
               "simulated_duration)");
  r = request();
  r["options"] = {{"max_duration", 61}};
  expect_error(r, "out_of_range", "options.max_duration", "must be in (0, 60], got 61");
  r = request();
  r["options"] = {{"max_duration", 5}, {"simulated_duration", 4}};
  expect_error(r, "out_of_range", "options.simulated_duration",
               "must be in [5, 100000], got 4");
  r = request();
  r["model"] = "paper-crane";
  expect_error(r, "invalid_value", "model",
               "unknown preset \"paper-crane\" (presets: paper-servo, paper-ideal)");
  r = request();
  r["end"] = r["start"];
  expect_error(r, "out_of_range", "end", "start and end are the same configuration");
  expect_error(json::array(), "wrong_type", "", "expected an object, got an array");
}

// Ideal actuators integrate the command exactly, so the joints end where asked, and the
// commanded rates integrate (trapezoid rule, exact for piecewise-linear rates sampled at their
// knots) to the requested distance.
TEST(SimulationSolver, IdealRunEndsAtTheRequestedConfiguration) {
  SimulationSolver s;
  const json canonical = s.canonicalize(request(20.0));
  const json result = s.solve(canonical, [](double, std::int64_t) {}, [] { return false; });
  EXPECT_EQ(result["solver"]["stop_reason"], "completed");
  EXPECT_NEAR(result["predicted"]["final"]["slew"].get<double>(), 20.0, 1e-9);
  EXPECT_NEAR(result["predicted"]["final"]["luff"].get<double>(), 40.0, 1e-9);
  const json& cmd = result["commands"];
  ASSERT_EQ(cmd["t"].size(), 501u);
  double slew_deg = 0, luff_deg = 0;
  for (std::size_t k = 1; k < cmd["t"].size(); ++k) {
    const double dt = cmd["t"][k].get<double>() - cmd["t"][k - 1].get<double>();
    slew_deg += 0.5 * dt * (cmd["slew_rate"][k].get<double>() + cmd["slew_rate"][k - 1].get<double>());
    luff_deg += 0.5 * dt * (cmd["luff_rate"][k].get<double>() + cmd["luff_rate"][k - 1].get<double>());
  }
  EXPECT_NEAR(slew_deg, 20.0, 1e-3);
  EXPECT_NEAR(luff_deg, -5.0, 1e-3);
  EXPECT_FALSE(result["basis"].contains("hoist"));
}

TEST(SimulationSolver, StopsWhenAsked) {
  SimulationSolver s;
  json r = request();
  r["options"] = {{"simulated_duration", 1e5}};
  double last_progress = -1;
  const json result = s.solve(s.canonicalize(r), [&](double f, std::int64_t) { last_progress = f; },
                              [] { return true; });
  EXPECT_EQ(result["solver"]["stop_reason"], "stopped");
  EXPECT_LT(result["predicted"]["final"]["t"].get<double>(), 10.0);
  EXPECT_GE(last_progress, 0.0);
}

}  // namespace
}  // namespace swingfree::server
