// The swing sensor between a run and its consumer (private to the core): adds the model's
// constant offsets and reports the swing sensor_delay_s late, interpolating linearly between the
// run's own samples (before the delay has elapsed it reports the starting swing).
#pragma once

#include <cstddef>
#include <vector>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree::detail {

// True where the model's sensor differs from a perfect one.
bool has_sensor_effects(const Effects& effects);

class SensorStage final : public SampleSink {
 public:
  SensorStage(const Effects& effects, double sample_hz, SampleSink& downstream);
  bool on_sample(const Sample& sample) override;

 private:
  struct SwingPoint {
    double tangential_rad, radial_rad;
  };
  const Effects& effects_;
  SampleSink& downstream_;
  double delay_samples_;            // the delay in sample intervals
  std::vector<SwingPoint> history_;  // ring buffer of the most recent true swings
  std::size_t count_{0};            // samples seen
};

}  // namespace swingfree::detail
