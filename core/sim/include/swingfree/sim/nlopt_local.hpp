// A bounded local NLopt minimization over the unit box, safe against exceptions in the cost:
// they are caught inside NLopt's C callback, turned into a forced stop and rethrown afterwards.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlopt.h>

namespace swingfree::detail {

struct LocalSearch {
  nlopt_algorithm algorithm{NLOPT_LN_BOBYQA};
  int max_evaluations{200};
  double initial_step{0.1};  // in box units
  double xtol_rel{1e-4};
  double ftol_rel{1e-6};  // relative cost change that ends the search
};

struct LocalOutcome {
  std::vector<double> x;  // the best point evaluated
  double cost{0.0};
  nlopt_result status{NLOPT_FAILURE};
};

// Minimizes cost over [0, 1]^n from x0. stop() is asked after each evaluation; true ends the
// search (a forced stop) — cancellation, an exhausted budget or an early success.
LocalOutcome minimize_in_unit_box(const LocalSearch& search, const std::vector<double>& x0,
                                  const std::function<double(const double*)>& cost,
                                  const std::function<bool()>& stop);

// "FTOL_REACHED" and the like.
std::string nlopt_status_text(nlopt_result status);

}  // namespace swingfree::detail
