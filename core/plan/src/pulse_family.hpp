// Speed-limited pulses as a min_time family (Basis::piecewise_linear): per moving axis a train
// of trapezoidal pulses at the coast speed, each with its start and end time as unknowns (the
// ramps centred on them), then one hold after the last axis' end. Seeded from the speed-limited
// optimum of the linear pendulum (reference_duration.hpp) at that coast speed, with the
// dead-zone shortfall added to the travel; the hoist, which does not swing the payload, is one
// pulse. An axis whose servo would end its pulses with a position error beyond its rest band
// gets drain spikes (drain_spike.hpp).
#pragma once

#include <map>

#include "drain_spike.hpp"
#include "solve_family.hpp"

namespace swingfree::detail {

class PulseFamily final : public SolveFamily {
 public:
  explicit PulseFamily(const ManeuverRequest& r);
  const char* name() const override { return "speed-limited pulses"; }
  std::vector<double> seed(double fraction) const override;
  ManeuverPlan plan_at(const std::vector<double>& x, double fraction) const override;
  double unknown_scale(std::size_t j) const override;
  bool starts_at_upper_bound(std::size_t) const override { return false; }
  std::vector<double> pulls(const std::vector<double>& x) const override;

 private:
  struct AxisLayout {
    int pulses{0};
    bool drain{false};  // two more unknowns after the pulses: the drain spikes' areas / speed limit
  };
  const ManeuverRequest& r_;
  std::array<AxisSetup, kAxisCount> axes_{};
  std::vector<int> active_;
  double ramp_s_{kMinRamp_s};
  // Pulse times and the hold stay within the request's own time horizon (the one without
  // max_duration): a solve step cannot send a pulse, and every later simulation, far out.
  double horizon_s_{0.0};
  // The unknowns per active axis for each coast speed seeded: the optimum's pulse count depends
  // on the speed, and plan_at() decodes x in the layout its seed had.
  mutable std::map<double, std::vector<AxisLayout>> layouts_;
  DrainSpikes drains_;
};

}  // namespace swingfree::detail
