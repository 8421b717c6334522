// A command family as the min_time solve (family_search.cpp) sees it: a vector of unknowns per
// coast speed that decodes to a plan, the unknowns' scales, and weak pulls towards the shorter
// plan. Families: shaped speed steps (shaped_family.cpp) and speed-limited pulses
// (pulse_family.cpp).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "swingfree/plan/maneuver.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree::detail {

// Shortest ramp of a level change, s; at least two command samples, so the sampled history
// (linear between samples) flies the same profile. Each rise and fall costs about a ramp against
// the speed-limited optimum's instant steps (40 ms left the sweep's median 1.5 % longer).
constexpr double kMinRamp_s = 0.02;

struct AxisSetup {
  bool active{false};
  double requested{0.0};     // end - start
  double speed_limit{0.0};   // joint units per s
  double tolerance{0.0};     // joint tolerance; also the scale of the commanded distance
};

// The request's axes as a family sees them; ideal actuators with saturation allowed take the
// servo's saturated speed, which still bounds what a real crane can do.
std::array<AxisSetup, kAxisCount> axis_setups(const ManeuverRequest& r);
// The ramp every level change takes: kMinRamp_s, at least two command samples.
double level_ramp_s(const ManeuverRequest& r);
// The coast speed fraction axis a flies: beyond 1 (a saturated coast) not on the hoist, which
// has no drain spikes for the windup: its joint would go on after the command's end, and the
// plan's duration would no longer bound the motion.
double coast_fraction(Axis a, double fraction);
// The profile as its command samples every sample_s fly it (linear between samples, zero from
// the first sample at or after its end): knots on the sample grid wherever the slope changes.
RateProfile on_sample_grid(const RateProfile& exact, double sample_s);
// A swinging axis' servo as the drains of its error see it (drain spikes, return legs): its
// parameters, the position error it rests with at the start and the band it rests in (motor
// rad). None for the hoist (it does not swing the payload), without the servo model, under
// another saturation mode than `mode`, and for a servo without a rest state.
struct AxisServo {
  const ServoParams* params{nullptr};
  double start_error_rad{0.0};
  ServoRestBand band;
};
std::optional<AxisServo> axis_servo(const ManeuverRequest& r, Axis a, Saturation mode);

class SolveFamily {
 public:
  virtual ~SolveFamily() = default;
  virtual const char* name() const = 0;
  // The starting unknowns for a coast speed of `fraction` of the speed limit.
  virtual std::vector<double> seed(double fraction) const = 0;
  // The k-th other start at the same coast speed (k = 0, 1, ... until none), solved beside the
  // seed; plan_at() decodes in the layout of the seed made last.
  virtual std::optional<std::vector<double>> other_seed(double, int) const { return std::nullopt; }
  virtual ManeuverPlan plan_at(const std::vector<double>& x, double fraction) const = 0;
  // The duration the min_time continuation pins: continuous in the unknowns. A plan's own
  // duration steps where it ends on the command sample grid (rate histories, drain spikes), and
  // a pin that steps gives the solve no slope to follow.
  virtual double pinned_duration_s(const std::vector<double>& x, double fraction) const = 0;
  // The unknown that holds the command at zero after the last axis' end, s.
  virtual std::size_t hold_index(const std::vector<double>& x) const = 0;
  // The size of a meaningful change of unknown j (the solve works in these units).
  virtual double unknown_scale(std::size_t j) const = 0;
  // Whether unknown j starts at its upper bound (finite differences then look down).
  virtual bool starts_at_upper_bound(std::size_t j) const = 0;
  // Weak residual rows that prefer the shorter plan among those meeting the tolerances.
  virtual std::vector<double> pulls(const std::vector<double>& x) const = 0;
  // Whether a seed made so far gave an axis drain spikes: only then does another DrainSplit
  // start another path.
  virtual bool seeded_drain_spikes() const = 0;
};

}  // namespace swingfree::detail
