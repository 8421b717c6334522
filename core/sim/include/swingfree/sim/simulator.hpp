// Simulation of a crane run: the joint servos (or ideal actuators) driven by joint-rate commands,
// and the payload driven by the resulting joint motion. Fixed-step classic Runge-Kutta (RK4),
// the servo loops in sub-steps of the payload's step, with every step boundary on the sample grid
// and on the commands' knots, so a step never straddles a kink of the command (docs/physics.md,
// "Integration").
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"

namespace swingfree {

// Where a run starts: at rest, servos in equilibrium, measured joints at these values.
struct StartConfiguration {
  double slew_rad{0.0};
  double luff_rad{0.0};
  double cable_m{1.0};
};

struct SimulationOptions {
  double duration_s{0.0};     // simulated span, from t = 0
  double sample_hz{100.0};    // output samples at t = k / sample_hz, k = 0, 1, ...
  // The payload's step bound; the step divides the sample interval. The servo loops take
  // sub-steps within it of at most the model's servo_stable_step_s, unless that is below a
  // sixteenth of this bound (then a sixteenth).
  double max_step_s{0.01};
};

// The largest fixed RK4 step at which the model's servo loops stay stable (HUGE_VAL for ideal
// actuators): the motor's fast pole, made faster by the slope of a coulomb friction's rounded
// sign (Km F / width). simulate() never steps longer, down to a sixteenth of its step bound.
double servo_stable_step_s(const CraneModel& model);

// The shortest servo sub-step a run takes, as a share of its payload step bound
// (SimulationOptions::max_step_s).
inline constexpr double kMinServoStepShare = 1.0 / 16.0;

// One output sample. Joint values: slew and luff in rad, cable length in m (rates per s).
struct Sample {
  double t_s{0.0};
  std::array<double, kAxisCount> cmd_rate{};    // commanded joint rates
  std::array<double, kAxisCount> joint{};       // measured joint positions
  std::array<double, kAxisCount> joint_rate{};  // measured joint rates
  double swing_tangential_rad{0.0};
  double swing_radial_rad{0.0};
};

// Receives samples in time order. Return false to stop the run early.
class SampleSink {
 public:
  virtual ~SampleSink() = default;
  virtual bool on_sample(const Sample& sample) = 0;
};

// Appends every sample to a vector.
class SampleCollector final : public SampleSink {
 public:
  explicit SampleCollector(std::vector<Sample>& out) : out_(out) {}
  bool on_sample(const Sample& sample) override {
    out_.push_back(sample);
    return true;
  }

 private:
  std::vector<Sample>& out_;
};

enum class SimulationStatus {
  completed,  // all samples delivered
  stopped,    // the sink asked to stop
  diverged,   // the state became non-finite; samples end before it
};

SimulationStatus simulate(const CraneModel& model, const JointCommands& commands,
                          const StartConfiguration& start, const SimulationOptions& options,
                          SampleSink& sink);

// The index of the last sample simulate() delivers: the last k with k / sample_hz within the
// duration (to rounding).
std::size_t last_sample_index(const SimulationOptions& options);

struct RunLog {
  std::vector<Sample> samples;
  SimulationStatus status{SimulationStatus::completed};
};

// Convenience: every sample of a run, in memory.
RunLog simulate_run(const CraneModel& model, const JointCommands& commands,
                    const StartConfiguration& start, const SimulationOptions& options);

// End of the commands plus four small-amplitude pendulum periods at the start cable length: the
// default duration of a run and the end of the seed paper's residual window.
double default_duration_s(const CraneModel& model, const JointCommands& commands,
                          const StartConfiguration& start);

}  // namespace swingfree
