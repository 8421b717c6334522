// Joint-rate commands: per axis a piecewise-linear rate between knots, zero before the first and
// after the last knot (the run-log convention of docs/run-log.md). Slew and luff in rad/s, hoist
// in m/s of cable (positive pays cable out).
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "swingfree/sim/crane_model.hpp"

namespace swingfree {

// The command on one linear piece: rate(t) = rate0 + slope * (t - t0), and its integral from 0.
struct RateSegment {
  double t0_s{0.0};
  double rate0{0.0};
  double slope{0.0};
  double integral0{0.0};  // integral of the rate from 0 to t0
  double rate(double t_s) const { return rate0 + slope * (t_s - t0_s); }
  double integral(double t_s) const {
    const double dt = t_s - t0_s;
    return integral0 + dt * (rate0 + 0.5 * slope * dt);
  }
};

class RateProfile {
 public:
  RateProfile() = default;
  // Knot times must be non-decreasing and non-negative; two knots at one time make a jump.
  RateProfile(std::vector<double> t_s, std::vector<double> rate);

  const std::vector<double>& knot_times_s() const { return t_s_; }
  const std::vector<double>& knot_rates() const { return rate_; }
  bool empty() const { return t_s_.empty(); }
  double end_time_s() const { return t_s_.empty() ? 0.0 : t_s_.back(); }

  // The piece that holds at time t (the later one at a knot).
  RateSegment segment_at(double t_s) const;
  double rate_at(double t_s) const { return segment_at(t_s).rate(t_s); }
  double integral_to(double t_s) const { return segment_at(t_s).integral(t_s); }

 private:
  std::vector<double> t_s_;
  std::vector<double> rate_;
  std::vector<double> integral_;  // integral of the rate from 0 to each knot
};

struct JointCommands {
  std::array<RateProfile, kAxisCount> axis{};  // indexed by Axis
  const RateProfile& of(Axis a) const { return axis[static_cast<int>(a)]; }
  RateProfile& of(Axis a) { return axis[static_cast<int>(a)]; }
  double end_time_s() const;
};

}  // namespace swingfree
