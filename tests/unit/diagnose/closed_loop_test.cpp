// The closed loop (closed_loop.hpp): a maneuver optimized on the calibrated model of a diagnosis
// and flown on the crane the runs came from (the independent engine with the effect) is
// swing-free there, residual within 2 % of the swing peak and slew and luff held within 0.2 deg,
// where the nominal model's plan is not. A sensor effect moves no load: the nominal plan is
// swing-free on that crane already, and the calibrated one too (the optimizer plans on the
// load's swing, not the sensor's readings).
#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "closed_loop.hpp"
#include "swingfree/api/diagnosis_json.hpp"

namespace swingfree {
namespace {

constexpr double kMaxResidualPct = 2.0;
constexpr double kMaxHeldError_deg = 0.2;

bool swing_free(const testing::FlownPlan& p, bool holds_joints) {
  return p.on_truth.completed && p.on_truth.residual_of_peak_pct <= kMaxResidualPct &&
         (!holds_joints || p.held_joint_error_deg() <= kMaxHeldError_deg);
}

class ClosedLoop : public ::testing::TestWithParam<int> {};

TEST_P(ClosedLoop, TheCalibratedModelsPlanIsSwingFreeOnTheTrueCrane) {
  const testing::ClosedLoopCase c = testing::closed_loop_cases()[GetParam()];
  const testing::ClosedLoopResult r = testing::run_closed_loop(c);
  const testing::FlownPlan& nominal = r.nominal_plan;
  const testing::FlownPlan& calibrated = r.calibrated_plan;
  SCOPED_TRACE(c.name + ": " + api::diagnosis_summary(r.report));
  ASSERT_FALSE(r.report.selected.empty());
  EXPECT_FALSE(r.report.unexplained);
  EXPECT_EQ(swing_free(nominal, c.holds_joints), !c.nominal_plan_fails)
      << "nominal plan on the true crane: residual " << nominal.on_truth.residual_of_peak_pct
      << " %, held joints " << nominal.held_joint_error_deg() << " deg";
  EXPECT_TRUE(calibrated.feasible);
  EXPECT_TRUE(swing_free(calibrated, c.holds_joints))
      << "calibrated plan on the true crane: residual " << calibrated.on_truth.residual_of_peak_pct
      << " %, held joints " << calibrated.held_joint_error_deg() << " deg";
}

INSTANTIATE_TEST_SUITE_P(Cases, ClosedLoop,
                         ::testing::Range(0, static_cast<int>(testing::closed_loop_cases().size())),
                         [](const auto& info) {
                           const std::string label = testing::closed_loop_cases()[info.param].name;
                           std::string name;
                           for (char ch : label) {
                             name += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace swingfree
