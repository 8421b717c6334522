#include "swingfree/plan/slew_luff_pulses.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include "pulse_slsqp.hpp"
#include "swingfree/plan/reference_duration.hpp"

namespace swingfree {

namespace {

using Complex = std::complex<double>;

// Residual (in kicks) and travel errors (in rad) that count as met.
constexpr double kConditionTolerance = 1e-8;

// The problem in the pendulum's phase s = W t. Unknowns: the slew pulses' starts, their ends,
// the luff pulses' starts, their ends, then the plan's end.
struct Problem {
  int slew_pulses{0};
  int luff_pulses{0};
  double slew_rate{0.0};  // slew per unit phase while a slew pulse runs (rad)
  double luff_rate{0.0};  // luff per unit phase while a luff pulse runs (rad)
  std::vector<double> luff_sign;  // per luff pulse
  double slew_travel{0.0};
  double luff_travel{0.0};
  double luff_start{0.0};
  double boom_over_radius{0.0};   // boom length / start radius
  double pivot_over_radius{0.0};  // pivot offset / start radius
  int slew_start(int j) const { return j; }
  int slew_end(int j) const { return slew_pulses + j; }
  int luff_start_at(int j) const { return 2 * slew_pulses + j; }
  int luff_end(int j) const { return 2 * slew_pulses + luff_pulses + j; }
  int end() const { return 2 * (slew_pulses + luff_pulses); }
  int unknowns() const { return end() + 1; }
  // Without the slew the tip moves on a line through the slew axis and the two circular modes
  // are each other's conjugates: one of them, and the luff's travel.
  int conditions() const { return slew_pulses > 0 ? 6 : 3; }
  // One speed step's kick: the slew's at the start radius, else the luff's there.
  double kick() const {
    return slew_pulses > 0 ? slew_rate : luff_rate * boom_over_radius * std::sin(luff_start);
  }
};

// integral_0^h e^(i k t) dt
Complex exponential_integral(double k, double h) {
  const Complex i(0.0, 1.0);
  if (std::abs(k * h) < 1e-9) return h * (1.0 + 0.5 * i * k * h);
  return (std::exp(i * k * h) - 1.0) / (i * k);
}

struct RateEdge {
  double at{0.0};
  double slew{0.0};  // change of the slew rate
  double luff{0.0};  // change of the luff rate
};

// Both circular modes integral v e^(i (theta -+ s)) ds of the tip velocity over the start
// radius, divided by a speed step's (in kicks); `travel` gets both axes' travel.
std::array<Complex, 2> mode_sums(const Problem& p, const double* x, double travel[2]) {
  std::vector<RateEdge> edges;
  for (int j = 0; j < p.slew_pulses; ++j) {
    edges.push_back({x[p.slew_start(j)], p.slew_rate, 0.0});
    edges.push_back({x[p.slew_end(j)], -p.slew_rate, 0.0});
  }
  for (int j = 0; j < p.luff_pulses; ++j) {
    const double rate = p.luff_sign[j] * p.luff_rate;
    edges.push_back({x[p.luff_start_at(j)], 0.0, rate});
    edges.push_back({x[p.luff_end(j)], 0.0, -rate});
  }
  std::stable_sort(edges.begin(), edges.end(),
                   [](const RateEdge& l, const RateEdge& r) { return l.at < r.at; });
  const Complex i(0.0, 1.0);
  std::array<Complex, 2> modes{Complex(0.0), Complex(0.0)};
  double theta = 0.0, luff = p.luff_start, w = 0.0, a = 0.0;
  const double b = 0.5 * p.boom_over_radius;
  for (std::size_t k = 0; k < edges.size(); ++k) {
    w += edges[k].slew;
    a += edges[k].luff;
    const double from = edges[k].at;
    const double h = k + 1 < edges.size() ? edges[k + 1].at - from : 0.0;
    if (h <= 0.0) continue;
    // v e^(-i theta) = i (w p + b (a + w) e^(i luff) + b (w - a) e^(-i luff)) over the radius,
    // the luff moving at a and the slew at w.
    const Complex up = b * (a + w) * std::exp(i * luff), down = b * (w - a) * std::exp(-i * luff);
    for (int m = 0; m < 2; ++m) {
      const double sign = m == 0 ? -1.0 : 1.0, k0 = w + sign;
      modes[m] += i * std::exp(i * (theta + sign * from)) *
                  (w * p.pivot_over_radius * exponential_integral(k0, h) +
                   up * exponential_integral(k0 + a, h) + down * exponential_integral(k0 - a, h));
    }
    theta += w * h;
    luff += a * h;
  }
  travel[0] = theta;
  travel[1] = luff - p.luff_start;
  for (Complex& m : modes) m /= p.kick();
  return modes;
}

void condition_values(const Problem& p, const double* x, double* out) {
  double travel[2] = {0.0, 0.0};
  const std::array<Complex, 2> modes = mode_sums(p, x, travel);
  out[0] = modes[0].real();
  out[1] = modes[0].imag();
  if (p.slew_pulses == 0) {
    out[2] = travel[1] - p.luff_travel;
    return;
  }
  out[2] = modes[1].real();
  out[3] = modes[1].imag();
  out[4] = travel[0] - p.slew_travel;
  out[5] = travel[1] - p.luff_travel;
}

// Each axis' pulses in order, the plan's end after both axes' last pulse, an excursion's first
// pulse within its bound.
detail::PulseProblem pulse_problem(const Problem& p, double max_excursion) {
  detail::PulseProblem out;
  out.unknowns = p.unknowns();
  out.objective = p.end();
  out.condition_count = p.conditions();
  out.conditions = [p](const double* x, double* values) { condition_values(p, x, values); };
  out.condition_tolerance =
      kConditionTolerance * std::max({1.0, p.slew_travel, std::abs(p.luff_travel)});
  const auto in_order = [&](int pulses, auto start, auto end) {
    for (int j = 0; j < pulses; ++j) {
      out.ordering.push_back({{{start(j), 1.0}, {end(j), -1.0}}});
      if (j + 1 < pulses) out.ordering.push_back({{{end(j), 1.0}, {start(j + 1), -1.0}}});
    }
    if (pulses > 0) out.ordering.push_back({{{end(pulses - 1), 1.0}, {p.end(), -1.0}}});
  };
  in_order(p.slew_pulses, [&](int j) { return p.slew_start(j); },
           [&](int j) { return p.slew_end(j); });
  in_order(p.luff_pulses, [&](int j) { return p.luff_start_at(j); },
           [&](int j) { return p.luff_end(j); });
  if (p.luff_travel == 0.0 && p.luff_pulses > 0) {
    out.ordering.push_back({{{p.luff_end(0), p.luff_rate}, {p.luff_start_at(0), -p.luff_rate}},
                            -max_excursion});
  }
  return out;
}

std::vector<FullSpeedRun> straight_line_runs(double travel_rad, double speed_rad_s,
                                             const SlewLuffSetup& s) {
  if (travel_rad == 0.0) return {};
  return full_speed_runs(speed_limited_optimum(std::abs(travel_rad) / speed_rad_s,
                                               CableRamp{s.cable_m, s.cable_m, 0.0},
                                               s.gravity_mps2));
}

Problem problem_of(const SlewLuffSetup& s, int slew_pulses, int luff_pulses) {
  const double omega = std::sqrt(s.gravity_mps2 / s.cable_m);
  const double radius = s.pivot_offset_m + s.boom_length_m * std::cos(s.luff_start_rad);
  Problem p;
  p.slew_pulses = slew_pulses;
  p.luff_pulses = luff_pulses;
  p.slew_rate = s.slew_speed_rad_s / omega;
  p.luff_rate = s.luff_speed_rad_s / omega;
  for (int j = 0; j < luff_pulses; ++j) p.luff_sign.push_back(luff_pulse_sign(s, j));
  p.slew_travel = std::abs(s.slew_travel_rad);
  p.luff_travel = s.luff_travel_rad;
  p.luff_start = s.luff_start_rad;
  p.boom_over_radius = s.boom_length_m / radius;
  p.pivot_over_radius = s.pivot_offset_m / radius;
  return p;
}

}  // namespace

double luff_pulse_sign(const SlewLuffSetup& setup, int k) {
  if (setup.luff_travel_rad != 0.0) return std::copysign(1.0, setup.luff_travel_rad);
  return k % 2 == 0 ? 1.0 : -1.0;
}

std::optional<SlewLuffPulses> slew_luff_pulses(const SlewLuffSetup& setup) {
  if ((setup.slew_travel_rad != 0.0 && !(setup.slew_speed_rad_s > 0.0)) ||
      !(setup.luff_speed_rad_s > 0.0) || !(setup.cable_m > 0.0) ||
      (setup.slew_travel_rad == 0.0 && setup.luff_travel_rad == 0.0)) {
    return std::nullopt;
  }
  const double omega = std::sqrt(setup.gravity_mps2 / setup.cable_m);
  const std::vector<FullSpeedRun> slew_runs =
      straight_line_runs(setup.slew_travel_rad, setup.slew_speed_rad_s, setup);
  std::vector<FullSpeedRun> luff_runs =
      straight_line_runs(setup.luff_travel_rad, setup.luff_speed_rad_s, setup);
  const bool excursion = luff_runs.empty();
  if (excursion && !(setup.max_excursion_rad > 0.0)) return std::nullopt;
  const Problem p = problem_of(setup, static_cast<int>(slew_runs.size()),
                               excursion ? 2 : static_cast<int>(luff_runs.size()));
  const detail::PulseProblem problem = pulse_problem(p, setup.max_excursion_rad);
  std::vector<double> guess(p.unknowns(), 0.0);
  for (int j = 0; j < p.slew_pulses; ++j) {
    guess[p.slew_start(j)] = omega * slew_runs[j].start_s;
    guess[p.slew_end(j)] = omega * slew_runs[j].end_s;
  }
  const double slew_end = p.slew_pulses > 0 ? guess[p.slew_end(p.slew_pulses - 1)] : 0.0;
  // Luff guesses as (start, end) per pulse in phase.
  std::vector<std::vector<std::pair<double, double>>> luff_guesses;
  if (excursion) {
    // The chord between the slew's ends dips inside the circle by radius (1 - cos(travel / 2)):
    // the luff excursion that takes the tip along it, as a first width.
    const double radius_per_luff = setup.boom_length_m * std::sin(setup.luff_start_rad) /
                                   (setup.pivot_offset_m +
                                    setup.boom_length_m * std::cos(setup.luff_start_rad));
    const double chord_width = (1.0 - std::cos(0.5 * std::min(p.slew_travel, 3.0))) /
                               (radius_per_luff * p.luff_rate);
    const double max_width = setup.max_excursion_rad / p.luff_rate;
    for (const auto& [raise, lower] : {std::pair{0.25, 0.75}, {0.1, 0.85}, {0.4, 0.6}}) {
      for (double width_share : {0.5, 1.0}) {
        const double width = std::min(width_share * chord_width, max_width);
        const double up = raise * slew_end, down = std::max(lower * slew_end, up + width);
        luff_guesses.push_back({{up, up + width}, {down, down + width}});
      }
    }
  } else {
    // The luff's own optimum from the start, ending with the slew, and centred on it (a luff
    // alone: from the start).
    const double luff_end = omega * luff_runs.back().end_s;
    const std::vector<double> shifts =
        p.slew_pulses > 0 ? std::vector{0.0, slew_end - luff_end, 0.5 * (slew_end - luff_end)}
                          : std::vector{0.0};
    for (double shift : shifts) {
      std::vector<std::pair<double, double>> pulses;
      for (const FullSpeedRun& run : luff_runs) {
        pulses.push_back({std::max(0.0, omega * run.start_s + shift),
                          std::max(0.0, omega * run.end_s + shift)});
      }
      luff_guesses.push_back(pulses);
    }
  }
  std::optional<std::vector<double>> best;
  for (const auto& luff : luff_guesses) {
    double end = slew_end;
    for (int j = 0; j < p.luff_pulses; ++j) {
      guess[p.luff_start_at(j)] = luff[j].first;
      guess[p.luff_end(j)] = luff[j].second;
      end = std::max(end, luff[j].second);
    }
    guess[p.end()] = end;
    const auto x = detail::solve_pulse_problem(problem, guess);
    if (x && (!best || (*x)[p.end()] < (*best)[p.end()])) best = x;
  }
  if (!best) return std::nullopt;
  const std::vector<double>& x = *best;
  SlewLuffPulses plan;
  for (int j = 0; j < p.slew_pulses; ++j) {
    plan.slew.push_back({x[p.slew_start(j)] / omega, x[p.slew_end(j)] / omega});
  }
  for (int j = 0; j < p.luff_pulses; ++j) {
    plan.luff.push_back({x[p.luff_start_at(j)] / omega, x[p.luff_end(j)] / omega});
  }
  return plan;
}

double slew_luff_residual(const SlewLuffSetup& setup, const SlewLuffPulses& plan) {
  const double omega = std::sqrt(setup.gravity_mps2 / setup.cable_m);
  const Problem p = problem_of(setup, static_cast<int>(plan.slew.size()),
                               static_cast<int>(plan.luff.size()));
  std::vector<double> x(p.unknowns(), 0.0);
  for (int j = 0; j < p.slew_pulses; ++j) {
    x[p.slew_start(j)] = omega * plan.slew[j].start_s;
    x[p.slew_end(j)] = omega * plan.slew[j].end_s;
  }
  for (int j = 0; j < p.luff_pulses; ++j) {
    x[p.luff_start_at(j)] = omega * plan.luff[j].start_s;
    x[p.luff_end(j)] = omega * plan.luff[j].end_s;
  }
  double travel[2] = {0.0, 0.0};
  const std::array<Complex, 2> modes = mode_sums(p, x.data(), travel);
  return std::max(std::abs(modes[0]), std::abs(modes[1]));
}

}  // namespace swingfree
