// Speed-limited pulses as a min_time family (Basis::piecewise_linear): per moving axis a train
// of trapezoidal pulses at the coast speed, each with its start and end time as unknowns (the
// ramps centred on them), then one hold after the last axis' end. Seeded from the speed-limited
// optimum of the linear pendulum (reference_duration.hpp) at that coast speed, with the
// dead-zone shortfall added to the travel, and a moving slew also from the planar pendulum's
// pulse train (slew_pulse_train.hpp); the hoist, which does not swing the payload, is one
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
  // A moving slew's other seed: the straight-line optimum's pulses where the seed has the planar
  // train's (a slew alone), the planar train's otherwise.
  std::optional<std::vector<double>> second_seed(double fraction) const override;
  ManeuverPlan plan_at(const std::vector<double>& x, double fraction) const override;
  // The last pulse's end plus the hold (drain spikes follow it on the sample grid).
  double pinned_duration_s(const std::vector<double>& x, double fraction) const override;
  double unknown_scale(std::size_t j) const override;
  bool starts_at_upper_bound(std::size_t) const override { return false; }
  std::vector<double> pulls(const std::vector<double>& x) const override;

 private:
  struct AxisLayout {
    int pulses{0};
    bool drain{false};  // two more unknowns after the pulses: the drain spikes' areas / speed limit
  };
  std::vector<double> seed_from(double fraction, bool planar_slew) const;
  // The plan of x, and (where given) the last pulse's end plus the hold.
  ManeuverPlan decode(const std::vector<double>& x, double fraction, double* pulses_end_s) const;

  const ManeuverRequest& r_;
  std::array<AxisSetup, kAxisCount> axes_{};
  std::vector<int> active_;
  double ramp_s_{kMinRamp_s};
  // A slew alone (luff and cable fixed) is seeded first from the planar pendulum's pulse train
  // (slew_pulse_train.hpp), whose swing does not turn with the boom, then from the straight-line
  // optimum; a slew with the luff or the hoist the other way round (the luff's motion gives the
  // solve radial control, the train is computed on the mean cable).
  bool slew_on_fixed_circle_{false};
  // Pulse times and the hold stay within the request's own time horizon (the one without
  // max_duration): a solve step cannot send a pulse, and every later simulation, far out.
  double horizon_s_{0.0};
  // The unknowns per active axis for each coast speed seeded: the optimum's pulse count depends
  // on the speed, and plan_at() decodes x in the layout its seed had.
  mutable std::map<double, std::vector<AxisLayout>> layouts_;
  // Seeds made, by coast speed and kind (planar slew or not): the search seeds a coast speed
  // again to decode in its layout, and a seed's drain spikes take servo integrations.
  mutable std::map<std::pair<double, bool>, std::pair<std::vector<double>, std::vector<AxisLayout>>>
      seeds_;
  DrainSpikes drains_;
};

}  // namespace swingfree::detail
