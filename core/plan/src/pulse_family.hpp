// Speed-limited pulses as a min_time family (Basis::piecewise_linear): per moving axis a train
// of trapezoidal pulses at the coast speed, each with its start and end time as unknowns (the
// ramps centred on them), then one hold after the last axis' end. Seeded first from slew and
// luff pulses solved in the plane (slew_luff_pulses.hpp; a slew alone's luff goes out and back),
// then from the speed-limited optimum of the linear pendulum (reference_duration.hpp) at that
// coast speed, with the dead-zone shortfall added to the travel (not for a slew alone under
// saturation allowed, where the plane finds pulses), and a moving slew also from the planar
// pendulum's pulse train (slew_pulse_train.hpp). The hoist, which does not swing the payload, is
// one pulse. An axis whose servo would end its pulses with a position error beyond its rest band
// gets drain spikes (drain_spike.hpp) under saturation allowed; under avoid, where its joint
// would creep across the hold window, it overshoots and comes back (return_leg.hpp).
#pragma once

#include <map>

#include "drain_spike.hpp"
#include "swingfree/plan/reference_duration.hpp"
#include "swingfree/plan/slew_luff_pulses.hpp"
#include "solve_family.hpp"

namespace swingfree::detail {

class PulseFamily final : public SolveFamily {
 public:
  // split: how the seeds share a drain between the spikes.
  PulseFamily(const ManeuverRequest& r, DrainSplit split);
  const char* name() const override { return "speed-limited pulses"; }
  std::vector<double> seed(double fraction) const override;
  // The other seeds: the straight-line optimum's (not for a slew alone under saturation allowed
  // that has the plane's) and, for a moving slew, the planar train's (each wins some long slews,
  // where a slew alone's excursion is capped small).
  std::optional<std::vector<double>> other_seed(double fraction, int k) const override;
  ManeuverPlan plan_at(const std::vector<double>& x, double fraction) const override;
  // The last pulse's end plus the hold (drain spikes follow it on the sample grid).
  double pinned_duration_s(const std::vector<double>& x, double fraction) const override;
  std::size_t hold_index(const std::vector<double>& x) const override { return x.size() - 1; }
  double unknown_scale(std::size_t j) const override;
  bool starts_at_upper_bound(std::size_t) const override { return false; }
  std::vector<double> pulls(const std::vector<double>& x) const override;
  bool seeded_drain_spikes() const override;

 private:
  // How the slew and the luff are seeded: from the straight line's speed-limited optimum, from
  // the planar train (the slew), or from both axes' pulses solved in the plane.
  enum class SlewSeed { straight_line, planar, plane };
  struct AxisLayout {
    int axis{0};
    int pulses{0};
    bool drain{false};  // two more unknowns after the pulses: the drain spikes' areas / speed limit
    bool excursion{false};  // the luff's pulses raise the boom and lower it again
    int back_pulses{0};     // the last pulses run against the move: the return leg
  };
  // One axis' seed from the straight line's optimum or the planar train: its drain spikes, the
  // distance its pulses command and their runs, the last back_pulses of them a return leg.
  struct AxisSeed {
    std::optional<DrainSeed> drain;
    double commanded{0.0};
    std::vector<FullSpeedRun> runs;
    int back_pulses{0};
  };
  // The moving axes' seeds, the slew's from its planar train or the straight line; made once per
  // coast speed: the plane's seed starts from the straight line's (the commanded distances, drain
  // spikes and return legs, whose sizing takes servo integrations), and replaces the runs.
  const std::array<AxisSeed, kAxisCount>& axis_seeds(double fraction, bool planar_train) const;
  std::vector<double> seed_from(double fraction, SlewSeed kind) const;
  // The slew's and the luff's pulses in the plane for their commanded distances, from t = 0;
  // empty where none is found.
  std::optional<SlewLuffPulses> plane_pulses(double slew_rad, double luff_rad,
                                             double fraction) const;
  // The plan of x, and (where given) the last pulse's end plus the hold.
  ManeuverPlan decode(const std::vector<double>& x, double fraction, double* pulses_end_s) const;

  const ManeuverRequest& r_;
  std::array<AxisSetup, kAxisCount> axes_{};
  // Each axis' speed limit against its move (a return leg's).
  std::array<double, kAxisCount> back_speed_limit_{};
  std::vector<int> active_;
  double ramp_s_{kMinRamp_s};
  // A slew whose luff stays where it is (a slew alone, or with the hoist): its luff goes out and
  // back in the plane's seed.
  bool luff_still_{false};
  // The slew or the luff moves: the plane's seed applies.
  bool in_plane_{false};
  // That luff as its excursion moves it: both directions' speed limit and the joint tolerance.
  AxisSetup excursion_luff_{};
  // Pulse times and the hold stay within the request's own time horizon (the one without
  // max_duration): a solve step cannot send a pulse, and every later simulation, far out.
  double horizon_s_{0.0};
  // Seeds made, by coast speed and kind, with the unknowns per axis they have: the optimum's
  // pulse count depends on the speed, the search seeds a coast speed again to decode in its
  // layout, and a seed's drain spikes take servo integrations.
  mutable std::map<std::pair<double, SlewSeed>,
                   std::pair<std::vector<double>, std::vector<AxisLayout>>>
      seeds_;
  mutable std::map<std::pair<double, bool>, std::array<AxisSeed, kAxisCount>> axis_seeds_;
  // The kind seeded last at each coast speed: plan_at() decodes x in its layout.
  mutable std::map<double, SlewSeed> seeded_;
  const std::vector<AxisLayout>& layout_at(double fraction) const;
  DrainSpikes drains_;
};

}  // namespace swingfree::detail
