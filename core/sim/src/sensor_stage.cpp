#include "sensor_stage.hpp"

#include <algorithm>
#include <cmath>

namespace swingfree::detail {

bool has_sensor_effects(const Effects& e) {
  return e.sensor_delay_s > 0.0 || e.sensor_offset_tangential_rad != 0.0 ||
         e.sensor_offset_radial_rad != 0.0;
}

SensorStage::SensorStage(const Effects& effects, double sample_hz, SampleSink& downstream)
    : effects_(effects),
      downstream_(downstream),
      delay_samples_(std::max(0.0, effects.sensor_delay_s) * sample_hz),
      history_(static_cast<std::size_t>(std::ceil(delay_samples_)) + 2) {}

bool SensorStage::on_sample(const Sample& sample) {
  const std::size_t n = history_.size();
  history_[count_ % n] = {sample.swing_tangential_rad, sample.swing_radial_rad};
  ++count_;

  // The reported swing is the true swing at sample index (count_ - 1) - delay_samples_.
  const double wanted = std::max(0.0, static_cast<double>(count_ - 1) - delay_samples_);
  const std::size_t below = static_cast<std::size_t>(std::floor(wanted));
  const std::size_t above = std::min(below + 1, count_ - 1);
  const double frac = wanted - static_cast<double>(below);
  const SwingPoint& a = history_[below % n];
  const SwingPoint& b = history_[above % n];

  Sample reported = sample;
  reported.swing_tangential_rad =
      a.tangential_rad + frac * (b.tangential_rad - a.tangential_rad) +
      effects_.sensor_offset_tangential_rad;
  reported.swing_radial_rad =
      a.radial_rad + frac * (b.radial_rad - a.radial_rad) + effects_.sensor_offset_radial_rad;
  return downstream_.on_sample(reported);
}

}  // namespace swingfree::detail
