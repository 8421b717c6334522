#include "pulse_slsqp.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>

namespace swingfree::detail {

namespace {

void equalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                void* data) {
  const PulseProblem& p = *static_cast<const PulseProblem*>(data);
  p.conditions(x, result);
  if (grad == nullptr) return;
  std::vector<double> shifted(x, x + n), moved(m);
  for (unsigned k = 0; k < n; ++k) {
    const double step = 1e-7 * std::max(1.0, std::abs(x[k]));
    shifted[k] = x[k] + step;
    p.conditions(shifted.data(), moved.data());
    shifted[k] = x[k];
    for (unsigned row = 0; row < m; ++row) grad[row * n + k] = (moved[row] - result[row]) / step;
  }
}

void ordering(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const PulseProblem& p = *static_cast<const PulseProblem*>(data);
  if (grad != nullptr) std::fill(grad, grad + m * n, 0.0);
  for (unsigned row = 0; row < m; ++row) {
    result[row] = p.ordering[row].constant;
    for (const auto& [j, g] : p.ordering[row].terms) {
      result[row] += g * x[j];
      if (grad != nullptr) grad[row * n + j] = g;
    }
  }
}

double objective(unsigned n, const double* x, double* grad, void* data) {
  const int e = static_cast<const PulseProblem*>(data)->objective;
  if (grad != nullptr) {
    std::fill(grad, grad + n, 0.0);
    grad[e] = 1.0;
  }
  return x[e];
}

}  // namespace

std::optional<std::vector<double>> solve_pulse_problem(const PulseProblem& p,
                                                       std::vector<double> x) {
  const unsigned n = static_cast<unsigned>(p.unknowns);
  const unsigned rows = static_cast<unsigned>(p.ordering.size());
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, n);
  const std::vector<double> lower(n, 0.0);
  std::vector<double> upper = p.upper;
  upper.resize(n, HUGE_VAL);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  PulseProblem data = p;  // NLopt's callbacks take a non-const pointer
  nlopt_set_min_objective(opt, objective, &data);
  const std::vector<double> eq_tol(p.condition_count, 1e-12), order_tol(rows, 0.0);
  nlopt_add_equality_mconstraint(opt, p.condition_count, equalities, &data, eq_tol.data());
  if (rows > 0) nlopt_add_inequality_mconstraint(opt, rows, ordering, &data, order_tol.data());
  nlopt_set_xtol_rel(opt, 1e-10);
  nlopt_set_maxeval(opt, 500);
  double end = 0.0;
  const nlopt_result status = nlopt_optimize(opt, x.data(), &end);
  nlopt_destroy(opt);
  if (status < 0) return std::nullopt;
  std::vector<double> values(p.condition_count);
  p.conditions(x.data(), values.data());
  for (double v : values) {
    if (!(std::abs(v) <= p.condition_tolerance)) return std::nullopt;
  }
  std::vector<double> slack(rows);
  if (rows > 0) ordering(rows, slack.data(), n, x.data(), nullptr, &data);
  for (double v : slack) {
    if (v > 1e-9) return std::nullopt;
  }
  return x;
}

}  // namespace swingfree::detail
