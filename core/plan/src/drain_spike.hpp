// Drain spikes (docs/optimizer.md, "Draining the servo's position error"). A servo joint that
// moves far carries a position error (command minus joint) well beyond the band the servo rests
// in: the slew's integral path, ki*Km/(1 + kp*Km) = 0.088 1/s, would creep the joint for tens
// of seconds after the command ends. A brief command far beyond the saturated speed, opposite to
// that error, saturates the amplifier: the motor runs at its saturated speed while the command
// runs ahead, so the error drains within two command samples while the joint moves a little.
// That little is a kick to the payload. There are two spikes: one half an end period before the
// axis' command ends, one after it. Their signed areas are two more unknowns of the min_time
// families that use them, seeded with the whole drain in the spike after the end or half in each
// (DrainSplit).
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "swingfree/plan/maneuver.hpp"

namespace swingfree::detail {

// The spikes a command needs: their signed areas and the distance the command without them must
// travel so that the joint ends at its target (joint units: rad).
struct DrainSeed {
  double first_area{0.0};
  double end_area{0.0};
  double commanded{0.0};
};

// How a seed shares the drain between the spikes. Halves kick the linear pendulum equally half a
// period apart, so their kicks cancel there; on the servo a spike during a full-speed coast kicks
// several times harder than one at rest (the amplifier swings from one limit to the other), and
// the boom turns between them. The spike after the end alone kicks where the boom has stopped,
// a kick the end's own pulses can answer (docs/optimizer.md, "What the servo model allows").
enum class DrainSplit { end_spike, halves };

class DrainSpikes {
 public:
  DrainSpikes(const ManeuverRequest& r, DrainSplit split) : r_(r), split_(split) {}
  // The spikes for an axis' command, command_for(distance) being its rate history without them
  // that travels `distance`: seeded so that the servo (integrated alone) ends with its error in
  // the middle of its rest band and the joint on its target. None where the error already ends
  // within a tolerance of the band, for the hoist (it does not swing the payload), and where the
  // model has no servo or may not saturate.
  std::optional<DrainSeed> seed(Axis a,
                                const std::function<RateProfile(double)>& command_for) const;
  // Adds the spikes to the knots (t, v) of a command that ends at t.back(): the first half a
  // period before that end, the other from it.
  void add(Axis a, double first_area, double end_area, std::vector<double>* t,
           std::vector<double>* v) const;

 private:
  void add_spike(double area, double start_s, std::vector<double>* t,
                 std::vector<double>* v) const;

  const ManeuverRequest& r_;
  DrainSplit split_;
};
}  // namespace swingfree::detail
