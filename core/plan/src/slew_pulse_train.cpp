#include "swingfree/plan/slew_pulse_train.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>

#include "pulse_slsqp.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {

namespace {

using Complex = std::complex<double>;

constexpr int kPulses = 3;
constexpr int kUnknowns = 2 * kPulses;  // starts a_0..a_2, then ends b_0..b_2
// Residual (in kicks) and travel error (in rad) that count as met.
constexpr double kConditionTolerance = 1e-8;

// The problem in the pendulum's phase s = W t: a pulse train of rotation rate r = speed / W per
// unit phase must turn by `travel` with both circular modes at rest.
struct Problem {
  double rate{0.0};
  double travel{0.0};
};

// The two circular modes' sums over pulses [starts[j], ends[j]] in phase (divided by r, i.e. in
// kicks); `travel` gets the rotation.
std::array<Complex, 2> mode_sums(double rate, const double* starts, const double* ends, int count,
                                 double* travel) {
  const Complex i(0.0, 1.0);
  double theta = 0.0;
  std::array<Complex, 2> modes{Complex(0.0), Complex(0.0)};
  for (int j = 0; j < count; ++j) {
    const double a = starts[j], b = ends[j];
    for (int m = 0; m < 2; ++m) {
      const double f = rate + (m == 0 ? -1.0 : 1.0);
      modes[m] +=
          std::exp(i * (theta - rate * a)) * (std::exp(i * f * b) - std::exp(i * f * a)) / (i * f);
    }
    theta += rate * (b - a);
  }
  *travel = theta;
  return modes;
}

void condition_values(const Problem& p, const double* x, double* out) {
  double travel = 0.0;
  const std::array<Complex, 2> modes = mode_sums(p.rate, x, x + kPulses, kPulses, &travel);
  out[0] = modes[0].real();
  out[1] = modes[0].imag();
  out[2] = modes[1].real();
  out[3] = modes[1].imag();
  out[4] = travel - p.travel;
}

// Pulses in order: b_j >= a_j and a_(j+1) >= b_j, as a_j - b_j <= 0 and b_j - a_(j+1) <= 0; the
// objective is the last end.
detail::PulseProblem pulse_problem(const Problem& p) {
  detail::PulseProblem out;
  out.unknowns = kUnknowns;
  out.objective = kUnknowns - 1;
  out.condition_count = 5;
  out.conditions = [p](const double* x, double* values) { condition_values(p, x, values); };
  out.condition_tolerance = kConditionTolerance * std::max(1.0, p.travel);
  for (int j = 0; j < kPulses; ++j) {
    out.ordering.push_back({{{j, 1.0}, {kPulses + j, -1.0}}});
    if (j + 1 < kPulses) out.ordering.push_back({{{kPulses + j, 1.0}, {j + 1, -1.0}}});
  }
  return out;
}

// A symmetric train from the start: a first pulse of `first`, a gap, the middle pulse, the
// same gap and a last pulse of `first` (the shape the optimum has).
std::array<double, kUnknowns> symmetric_guess(double travel_phase, double first, double gap) {
  first = std::min(first, travel_phase / 3.0);
  const double middle = travel_phase - 2.0 * first;
  const std::array<double, kPulses> starts{0.0, first + gap, 2.0 * gap + first + middle};
  return {starts[0], starts[1], starts[2], first, starts[1] + middle, starts[2] + first};
}

}  // namespace

std::optional<std::vector<SlewPulse>> slew_pulse_train(double travel_rad, double speed_rad_s,
                                                       double cable_m, double gravity_mps2) {
  const double omega = std::sqrt(gravity_mps2 / cable_m);
  const Problem p{speed_rad_s / omega, std::abs(travel_rad)};
  if (!(p.rate > 0.0) || !(p.travel > 0.0)) return std::nullopt;
  const double travel_phase = p.travel / p.rate;
  // Guesses in pendulum phase (a period is 2 pi): short end pulses with wide gaps suit short
  // slews, a sixth of a period each suits long ones.
  const std::array<std::array<double, 2>, 3> guesses{
      {{travel_phase / 4.0, 0.9 * kPi}, {0.3 * kPi, 0.5 * kPi}, {0.9, 1.3}}};
  const detail::PulseProblem problem = pulse_problem(p);
  std::optional<std::vector<double>> best;
  for (const auto& [first, gap] : guesses) {
    const std::array<double, kUnknowns> guess = symmetric_guess(travel_phase, first, gap);
    const auto x = detail::solve_pulse_problem(problem, {guess.begin(), guess.end()});
    if (x && (!best || (*x)[kUnknowns - 1] < (*best)[kUnknowns - 1])) best = x;
  }
  if (!best) return std::nullopt;
  std::vector<SlewPulse> pulses;
  const double origin = (*best)[0];
  for (int j = 0; j < kPulses; ++j) {
    pulses.push_back({((*best)[j] - origin) / omega, ((*best)[kPulses + j] - origin) / omega});
  }
  return pulses;
}

double slew_pulse_residual(const std::vector<SlewPulse>& pulses, double speed_rad_s,
                           double cable_m, double gravity_mps2) {
  const double omega = std::sqrt(gravity_mps2 / cable_m);
  std::vector<double> starts, ends;
  for (const SlewPulse& pulse : pulses) {
    starts.push_back(omega * pulse.start_s);
    ends.push_back(omega * pulse.end_s);
  }
  double travel = 0.0;
  const std::array<Complex, 2> modes = mode_sums(speed_rad_s / omega, starts.data(), ends.data(),
                                                 static_cast<int>(pulses.size()), &travel);
  return std::max(std::abs(modes[0]), std::abs(modes[1]));
}

}  // namespace swingfree
