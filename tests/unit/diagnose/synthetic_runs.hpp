// Measured runs for the diagnosis tests, made by the independent engine (tests/independent_crane),
// never by the simulator the diagnosis predicts with: seeded random bang-coast-bang maneuvers
// (every second one back most of the way at about the same speed), flown on a "true" crane and logged as a real crane's logs would be
// (noise, encoder quantization, sample-time jitter, skew between channels).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "independent_crane/crane.hpp"
#include "independent_crane/sensor.hpp"
#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/sim/crane_model.hpp"

namespace swingfree::testing {

struct SyntheticSpec {
  int runs{4};
  std::uint32_t seed{1};
  independent_crane::SensorModel sensor{};  // its seed is replaced per run
  double residual_s{4.0};  // logged time after the last command
  bool move_luff{true};
  bool move_hoist{false};
  // Per axis (joint units per s; 0: none): the lowest peak command of its moves. A move drawn
  // slower is flown faster (same distance, shorter) so that, e.g., a servo axis saturates: an
  // amplifier bias shows only there, elsewhere the servo's position loop takes it out.
  std::array<double, kAxisCount> min_peak_rate{};
};

// The maneuvers of a spec: the operator's commands (bang-coast-bang knots), starts and how long
// each run is logged.
struct SyntheticManeuver {
  JointCommands commands;
  StartConfiguration start;
  double duration_s{0.0};
};
std::vector<SyntheticManeuver> synthetic_maneuvers(const SyntheticSpec& spec);

// The maneuvers of the spec flown on `truth` by the independent engine and logged by the spec's
// sensor.
std::vector<MeasuredRun> synthetic_runs(const independent_crane::Crane& truth,
                                        const SyntheticSpec& spec);
// The same for a crane that is exactly a model of the library.
std::vector<MeasuredRun> synthetic_runs(const CraneModel& truth, const SyntheticSpec& spec);

// What a perfect model still misses of logged swing, per swing channel (tangential, radial) and
// pooled over both, rad: the sensor noise and the logger's late reading, the swing rate times the
// channel's skew and jitter (read at t + skew + jitter instead of t: an error of
// rate x (skew + jitter), RMS rate_rms x sqrt(skew^2 + jitter^2)). The rate is the measured
// swing's, smoothed.
struct LoggerFloor {
  std::array<double, 2> channel_rad{};
  double pooled_rad{0.0};
};
LoggerFloor logger_floor(const std::vector<MeasuredRun>& runs,
                         const independent_crane::SensorModel& sensor);

}  // namespace swingfree::testing
