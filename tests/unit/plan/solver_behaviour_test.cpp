// Determinism, cancellation, exceptions from callbacks, and the reported solver information.
#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "paper_case.hpp"
#include "swingfree/plan/optimizer.hpp"

namespace swingfree {
namespace {

ManeuverRequest paper() { return test::paper_case(paper_servo_model(), Saturation::allowed, 4.7); }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Solver, SameRequestSameResultBits) {
  const ManeuverResult a = optimize(paper());
  const ManeuverResult b = optimize(paper());
  EXPECT_EQ(a.solver.evaluations, b.solver.evaluations);
  for (int i = 0; i < kAxisCount; ++i) {
    const BangCoastBang &pa = a.plan.axis[i].profile, &pb = b.plan.axis[i].profile;
    EXPECT_TRUE(same_bits(pa.tp1_s, pb.tp1_s) && same_bits(pa.tp2_s, pb.tp2_s) &&
                same_bits(pa.tf_s, pb.tf_s) && same_bits(pa.distance, pb.distance));
  }
  EXPECT_TRUE(same_bits(a.metrics_servo.residual_cost_rad_s, b.metrics_servo.residual_cost_rad_s));
  EXPECT_EQ(a.commands.slew_rate_rad_s, b.commands.slew_rate_rad_s);
}

TEST(Solver, ReportsItsAlgorithmsAndCommands) {
  int calls = 0;
  double last_fraction = 0.0;
  const ManeuverResult res = optimize(paper(), [&](double fraction, int evaluations) {
    ++calls;
    EXPECT_EQ(evaluations, calls);
    EXPECT_GE(fraction, last_fraction);
    last_fraction = fraction;
    return true;
  });
  EXPECT_EQ(res.solver.evaluations, calls);
  EXPECT_EQ(res.solver.version, std::string(kSolverVersion));
  EXPECT_EQ(res.solver.local_algorithm, "LN_BOBYQA");
  EXPECT_FALSE(res.solver.stop_reason.empty());
  EXPECT_FALSE(res.solver.cancelled);
  // Command history: 100 Hz from 0 through the first sample at or after tf, ending at rest.
  ASSERT_FALSE(res.commands.t_s.empty());
  EXPECT_EQ(res.commands.t_s.front(), 0.0);
  EXPECT_GE(res.commands.t_s.back(), res.duration_s);
  EXPECT_LT(res.commands.t_s.back(), res.duration_s + 0.01 + 1e-12);
  EXPECT_EQ(res.commands.slew_rate_rad_s.back(), 0.0);
  EXPECT_EQ(res.commands.hoist_rate_m_s.size(), res.commands.t_s.size());
}

TEST(Solver, CancelStopsWithinOneEvaluation) {
  const ManeuverResult res = optimize(paper(), [](double, int evaluations) {
    return evaluations < 25;
  });
  EXPECT_TRUE(res.solver.cancelled);
  EXPECT_EQ(res.solver.evaluations, 25);
  EXPECT_EQ(res.solver.stop_reason, "cancelled by the caller");
}

TEST(Solver, ExceptionFromTheCallbackPropagates) {
  ManeuverRequest r = paper();
  EXPECT_THROW(
      {
        try {
          optimize(r, [](double, int evaluations) {
            if (evaluations == 60) throw std::runtime_error("progress sink failed");
            return true;
          });
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "progress sink failed");
          throw;
        }
      },
      std::runtime_error);
}

TEST(Solver, DivergedSimulationIsACostNotACrash) {
  // A model whose servo gains make the integration blow up: every trial diverges, the optimizer
  // still returns, with metrics saying the run never completed.
  ManeuverRequest r = paper();
  r.model.actuators.of(Axis::slew).tau_s = 1e-6;
  const ManeuverResult res = optimize(r, {}, OptimizerSettings{4, 1, 20, 100, 0.005});
  EXPECT_FALSE(res.metrics_model.completed);
  EXPECT_LE(res.solver.evaluations, 100);
}

}  // namespace
}  // namespace swingfree
