// The optimizer's search space: a point of the unit box [0, 1]^n mapped to a maneuver plan, so
// that every point is a valid bang-coast-bang plan (tp1, tp2, coast >= 0) with every tf within
// the time limit and, under Saturation::avoid, every commanded peak rate within the linear range.
//
// Per moving axis, in order slew, luff, hoist:
//   x0: tf = tf_min + x0 (T - tf_min), tf_min = max(|distance| / speed limit, 0.2 T)
//   x1: half the pulse sum, s = (tp1 + tp2) / 2 = x1 * min(tf / 2, tf - |distance| / peak limit)
//   x2: split, tp1 = 2 s x2, tp2 = 2 s (1 - x2)
//   x3 (only with free distance): commanded distance = requested + (2 x3 - 1) * offset range
// The speed limit is speed_limit() (maneuver.hpp); the peak limit is the same under
// Saturation::avoid and +inf otherwise (Method 2 commands beyond saturation). The peak rate
// distance / (tf - s) then never exceeds the peak limit, and tc = tf - 2 s >= 0.
#pragma once

#include <array>
#include <vector>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree {

// Shortest axis duration as a fraction of the time limit: shorter pulses only add swing.
inline constexpr double kMinAxisDurationFraction = 0.2;

class PlanEncoding {
 public:
  // free_distance: the commanded distance of each moving axis is a variable too.
  PlanEncoding(const ManeuverRequest& r, bool free_distance);

  int dimension() const { return dimension_; }
  bool free_distance() const { return free_distance_; }
  // The plan at box point x (dimension() values in [0, 1]) for time limit T.
  ManeuverPlan decode(const double* x, double time_limit_s) const;
  // The box point whose decoding is closest to the plan (coordinates clamped to [0, 1]).
  std::vector<double> encode(const ManeuverPlan& plan, double time_limit_s) const;
  // Half-width of the commanded-distance variable's range on an axis (joint units).
  double offset_range(Axis a) const { return coding_[static_cast<int>(a)].offset_range; }

 private:
  struct AxisCoding {
    bool active{false};
    double requested{0.0};    // end - start, joint units
    double speed_limit{0.0};      // bounds tf from below: joint units per s, may be +inf
    double peak_rate_limit{0.0};  // bounds the commanded peak: the speed limit under avoid, else +inf
    double offset_range{0.0};
    int first{0};  // index of x0 in the box point
  };
  double tf_min(const AxisCoding& c, double distance, double time_limit_s) const;
  double pulse_sum_max(const AxisCoding& c, double distance, double tf_s) const;

  std::array<AxisCoding, kAxisCount> coding_{};
  bool free_distance_{false};
  int dimension_{0};
};

// How far a servo joint stops short of its command when it creeps to rest after moving
// `distance` (sign: the direction of motion): the dead-zone lets the motor stop while the
// integral path still holds an error, at the edge of the rest band for a slow approach (a
// brisk stop may end anywhere inside the band). The seeds add it to the commanded distance.
// Zero for ideal actuators.
double dead_zone_shortfall(const ManeuverRequest& r, Axis a, double distance);

}  // namespace swingfree
