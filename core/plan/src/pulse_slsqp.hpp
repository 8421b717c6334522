// The shortest pulse plan under equality conditions: NLopt SLSQP over pulse edge times (all
// >= 0), linear ordering rows, and smooth conditions whose gradients are taken by forward
// differences. Shared by the planar slew train (slew_pulse_train.cpp) and the slew and luff
// pulses in the plane (slew_luff_pulses.cpp).
#pragma once

#include <functional>
#include <optional>
#include <utility>
#include <vector>

namespace swingfree::detail {

struct PulseProblem {
  int unknowns{0};
  int objective{0};  // the unknown minimized (the plan's end)
  std::vector<double> upper;  // per unknown, +inf for none
  int condition_count{0};
  // out[0 .. condition_count) = 0 where met
  std::function<void(const double* x, double* out)> conditions;
  double condition_tolerance{0.0};  // |condition| that counts as met
  // Rows constant + sum(coefficient x[unknown]) <= 0.
  struct Row {
    std::vector<std::pair<int, double>> terms;
    double constant{0.0};
  };
  std::vector<Row> ordering;
};

// The solution from `guess`, or empty where SLSQP fails or ends off the conditions or the order.
std::optional<std::vector<double>> solve_pulse_problem(const PulseProblem& p,
                                                       std::vector<double> guess);

}  // namespace swingfree::detail
