// A gap that only a joint shows: a hoist motor lag barely swings the payload (the swing error of
// the nominal model stays at the logger's floor), but the cable follows its command late. The
// diagnosis must find the gap in the hoist joint, name the lag and fit its time constant.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "swingfree/diagnose/diagnosis.hpp"
#include "swingfree/sim/units.hpp"
#include "diagnosis_cases.hpp"
#include "synthetic_runs.hpp"
#include "withheld_effects.hpp"

namespace swingfree {
namespace {

// The confusion matrix's hoist-lag case of seed 2 (scripts/confusion_matrix.sh build 1 servo 4 2).
testing::DiagnosisCase hoist_lag_case() {
  for (testing::DiagnosisCase& c : testing::diagnosis_cases(paper_servo_model(), 1, 2u, 4)) {
    if (c.name == "motor_lag(hoist)") return c;
  }
  throw std::logic_error("no motor_lag(hoist) case");
}

TEST(JointOnlyGap, HoistMotorLagIsNamedFromTheCableLength) {
  const testing::DiagnosisCase c = hoist_lag_case();
  ASSERT_EQ(c.withheld.size(), 1u);
  const testing::WithheldEffect& w = c.withheld.front();
  const std::vector<MeasuredRun> runs = testing::synthetic_runs(c.truth, c.spec);
  const DiagnosisReport r = diagnose(c.nominal, runs);
  const testing::SyntheticSpec& spec = c.spec;

  // The swing alone shows no gap: what the nominal model misses is within the logger's floor
  // plus the 0.03 deg below which a swing gap is not significant.
  const double floor_rad = testing::logger_floor(runs, spec.sensor).pooled_rad;
  EXPECT_LT(r.heldout_rms_before_rad, floor_rad + deg_to_rad(0.03));
  // The hoist joint does: several times its floor before, about the floor after.
  EXPECT_GT(r.heldout_joint_rms_before_floors, 3.0);
  EXPECT_LT(r.heldout_joint_rms_after_floors, 1.0);
  EXPECT_TRUE(r.significant_gap);
  EXPECT_FALSE(r.unexplained);

  ASSERT_FALSE(r.selected.empty()) << "no effect found";
  const CandidateScore& top = r.selected.front();
  EXPECT_EQ(top.candidate.effect, EffectId::motor_lag) << top.candidate.label();
  ASSERT_TRUE(top.candidate.axis.has_value());
  EXPECT_EQ(*top.candidate.axis, Axis::hoist);
  EXPECT_EQ(r.nominal.where().stage, Stage::actuator);
  EXPECT_EQ(r.nominal.where().channel, axis_channel(Axis::hoist));
  for (std::size_t i = 0; i < top.values.size(); ++i) {
    const auto it = w.values.find(top.candidate.params[i].name);
    ASSERT_NE(it, w.values.end()) << top.candidate.params[i].name;
    EXPECT_NEAR(top.values[i], it->second.value, it->second.tolerance)
        << top.candidate.params[i].name;
  }
}

}  // namespace
}  // namespace swingfree
