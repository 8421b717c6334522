// How the independent engine's runs are logged: a data logger that stamps row k with the nominal
// time k / sample_hz but reads each channel a little off it (a common jitter per row and a fixed
// skew per channel), quantizes the encoders and adds Gaussian noise to the swing sensor.
#pragma once

#include <array>
#include <cstdint>

namespace independent_crane {

// Channels in run-log order: slew, luff, hoist, swing_tangential, swing_radial.
inline constexpr int kChannelCount = 5;

struct SensorModel {
  double sample_hz{100.0};
  double swing_noise_deg{0.02};    // standard deviation, per swing sample
  double joint_quantum_deg{0.01};  // slew and luff encoders
  double cable_quantum_m{1e-4};    // hoist encoder
  double jitter_s{0.0004};         // standard deviation of a row's read time, common to its channels
  // Read time of each channel after the row's (jittered) time; the swing sensor reads last.
  std::array<double, kChannelCount> skew_s{0.0, 0.0005, 0.001, 0.002, 0.002};
  std::uint32_t seed{1};

  // A logger without noise, quantization, jitter or skew (for tests of the engine itself).
  static SensorModel exact(double sample_hz = 100.0) {
    SensorModel s;
    s.sample_hz = sample_hz;
    s.swing_noise_deg = s.joint_quantum_deg = s.cable_quantum_m = s.jitter_s = 0.0;
    s.skew_s = {};
    return s;
  }
};

}  // namespace independent_crane
