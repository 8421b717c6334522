// A linear program with two equality rows and unit box bounds, the shape of the speed-limited
// optimum (reference_duration.cpp): maximize sum_k c_k u_k subject to sum_k u_k a_k = 0 (a_k in
// R^2) and 0 <= u_k <= 1. Small and special enough that its dual is solved directly rather than
// with a general LP solver.
#pragma once

#include <array>
#include <vector>

namespace swingfree::detail {

struct TwoRowLpSolution {
  double value{0.0};       // the optimal objective
  std::vector<double> u;   // an optimal point
};

// Solves the program through its dual, min over lambda in R^2 of sum_k max(0, c_k - lambda.a_k)
// (convex and piecewise linear): exactly in lambda_2 for a given lambda_1 (a sorted sweep of the
// kinks), by golden section in lambda_1. The primal point takes u_k = 1 where the reduced cost
// c_k - lambda.a_k is positive, 0 where negative, and solves the two rows on the ties.
TwoRowLpSolution solve_two_row_lp(const std::vector<double>& c,
                                  const std::vector<std::array<double, 2>>& a);

// The optimal objective alone, without recovering a point (the same dual minimum).
double two_row_lp_value(const std::vector<double>& c, const std::vector<std::array<double, 2>>& a);

}  // namespace swingfree::detail
