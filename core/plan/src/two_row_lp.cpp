#include "two_row_lp.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace swingfree::detail {

namespace {

using Row = std::array<double, 2>;

// The first kink, in ascending y, at which the running sum of the rises reaches `needed` (the
// largest kink if none does): a weighted quantile by quickselect, linear on average where a full
// sort of the kinks would be n log n — the dual is evaluated some fifty times per program.
double first_kink_reaching(std::vector<std::pair<double, double>>* kinks, double needed) {
  auto lo = kinks->begin(), hi = kinks->end();
  while (hi - lo > 1) {
    const auto mid = lo + (hi - lo) / 2;
    std::nth_element(lo, mid, hi);
    double below = 0.0;  // the rises of the kinks left of mid, all at or below it
    for (auto k = lo; k != mid; ++k) below += k->second;
    if (below >= needed) {
      hi = mid;
    } else if (below + mid->second >= needed) {
      return mid->first;
    } else {
      needed -= below + mid->second;
      lo = mid + 1;
      if (lo == hi) return std::max_element(kinks->begin(), kinks->end())->first;
    }
  }
  return lo->first;
}

// min over y of sum_k max(0, c_k - x a_k0 - y a_k1), exact. Each term is convex with one kink at
// y = (c_k - x a_k0) / a_k1; the slope starts at -sum(a_k1 > 0) and each kink raises it by
// |a_k1|, so the minimum is at the kink where the slope turns non-negative.
double minimize_over_second(const std::vector<double>& c, const std::vector<Row>& a, double x,
                            double* y_out) {
  std::vector<std::pair<double, double>> kinks;  // (y, |a_k1|)
  kinks.reserve(c.size());
  double initial_descent = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (a[k][1] == 0.0) continue;
    kinks.emplace_back((c[k] - x * a[k][0]) / a[k][1], std::abs(a[k][1]));
    if (a[k][1] > 0.0) initial_descent += a[k][1];
  }
  const double y = kinks.empty() ? 0.0 : first_kink_reaching(&kinks, initial_descent);
  double value = 0.0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    value += std::max(0.0, c[k] - x * a[k][0] - y * a[k][1]);
  }
  *y_out = y;
  return value;
}

// Golden-section search of a convex function on [lo, hi].
template <typename F>
double golden_minimum(F f, double lo, double hi, int iterations) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int i = 0; i < iterations; ++i) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  return f1 <= f2 ? x1 : x2;
}

// u on the ties so that sum_k u_k a_k = 0 holds with the other u fixed: projected gradient on the
// squared row residual, u in [0, 1]. Any such u is optimal (complementary slackness).
void solve_ties(const std::vector<Row>& a, const std::vector<std::size_t>& ties,
                std::vector<double>* u) {
  double norm_sq = 0.0;
  for (std::size_t k : ties) norm_sq += a[k][0] * a[k][0] + a[k][1] * a[k][1];
  if (norm_sq == 0.0) return;
  for (int it = 0; it < 500; ++it) {
    Row residual{0.0, 0.0};
    for (std::size_t k = 0; k < a.size(); ++k) {
      residual[0] += (*u)[k] * a[k][0];
      residual[1] += (*u)[k] * a[k][1];
    }
    for (std::size_t k : ties) {
      const double grad = residual[0] * a[k][0] + residual[1] * a[k][1];
      (*u)[k] = std::clamp((*u)[k] - grad / norm_sq, 0.0, 1.0);
    }
  }
}

// The dual's minimum: lambda = (x, y) and its value, on the rows scaled to the objective's size
// (so that lambda is of order one).
struct DualMinimum {
  double x{0.0}, y{0.0}, value{0.0};
  double c_max{0.0};
  std::vector<Row> scaled;
};

DualMinimum minimize_dual(const std::vector<double>& c, const std::vector<Row>& a) {
  DualMinimum d;
  d.c_max = std::accumulate(c.begin(), c.end(), 0.0,
                            [](double m, double v) { return std::max(m, std::abs(v)); });
  Row row_max{0.0, 0.0};
  for (const Row& r : a) {
    for (int i = 0; i < 2; ++i) row_max[i] = std::max(row_max[i], std::abs(r[i]));
  }
  d.scaled.resize(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int i = 0; i < 2; ++i) {
      d.scaled[k][i] = row_max[i] > 0.0 ? a[k][i] * d.c_max / row_max[i] : 0.0;
    }
  }
  const auto dual = [&](double x) { return minimize_over_second(c, d.scaled, x, &d.y); };
  // Bracket the minimizer in the first coordinate: a convex function that grew from 0 to +-B
  // has its minimizer inside.
  const double at_zero = dual(0.0);
  double bound = 4.0;
  while (bound < 1e6 && (dual(bound) < at_zero || dual(-bound) < at_zero)) bound *= 4.0;
  d.x = golden_minimum(dual, -bound, bound, 48);
  d.value = dual(d.x);
  return d;
}

}  // namespace

double two_row_lp_value(const std::vector<double>& c, const std::vector<Row>& a) {
  return minimize_dual(c, a).value;
}

TwoRowLpSolution solve_two_row_lp(const std::vector<double>& c, const std::vector<Row>& a) {
  const DualMinimum d = minimize_dual(c, a);
  TwoRowLpSolution out;
  out.value = d.value;
  out.u.assign(c.size(), 0.0);
  std::vector<std::size_t> ties;
  const double tie_tolerance = 1e-9 * d.c_max;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const double reduced = c[k] - d.x * d.scaled[k][0] - d.y * d.scaled[k][1];
    if (reduced > tie_tolerance) {
      out.u[k] = 1.0;
    } else if (reduced >= -tie_tolerance) {
      out.u[k] = 0.5;
      ties.push_back(k);
    }
  }
  solve_ties(d.scaled, ties, &out.u);
  return out;
}

}  // namespace swingfree::detail
