// A measured run as the diagnosis sees it (commands, start, measured joints and swing on a uniform
// sample grid, all SI), and the signals a model predicts for it: the full chain driven by the
// run's commands, or the payload alone driven by the run's measured joints.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/payload_replay.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/request_issue.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree {

// One measured run. Sample k is at t = k / sample_hz; every signal has size() samples.
struct MeasuredRun {
  std::string name;           // for messages and the report, e.g. the file it came from
  double sample_hz{100.0};
  JointCommands commands{};   // the commanded joint rates of the run
  StartConfiguration start{};  // the joints of the first sample
  std::array<std::vector<double>, kAxisCount> joint{};  // measured joints: rad, rad, m
  std::vector<double> swing_tangential_rad;
  std::vector<double> swing_radial_rad;

  std::size_t size() const { return swing_tangential_rad.size(); }
  double duration_s() const;
};

// Every problem that keeps a set of runs from being diagnosed: fewer than two runs, a run with
// fewer than 3 samples, unequal signal lengths, a non-positive sample rate, non-finite samples,
// no command at all. `field` is "runs[i]" (with the run's name in the message).
std::vector<RequestIssue> validate_runs(const std::vector<MeasuredRun>& runs);

// What a model predicts for a run, on the run's sample grid.
struct RunSignals {
  std::array<std::vector<double>, kAxisCount> joint{};       // rad, rad, m (full chain only)
  std::array<std::vector<double>, kAxisCount> joint_rate{};  // per s (full chain only)
  std::vector<double> swing_tangential_rad;
  std::vector<double> swing_radial_rad;
  bool completed{false};  // false: the simulation diverged; the signals are incomplete
};

// The full chain: the model driven by the run's commands from its start.
RunSignals simulate_signals(const CraneModel& model, const MeasuredRun& run);

// The payload stage: the model's payload driven by a joint path on the run's grid (swing only).
RunSignals replay_signals(const CraneModel& model, const JointPath& path);

// Local quadratic least-squares fit of each sample over +-half_width samples (fewer at the ends):
// the smoothed value and its time derivative, for a signal sampled at sample_hz.
struct SmoothedSignal {
  std::vector<double> value;
  std::vector<double> rate;
};
SmoothedSignal smooth_local_quadratic(const std::vector<double>& y, double sample_hz,
                                      int half_width);

// A joint signal smoothed as the diagnosis smooths every joint: a local quadratic over 0.1 s
// either side (encoder quantization would otherwise be differentiated twice by the payload
// replay). Applied to simulated joints too, so that measured and simulated rates compare alike.
SmoothedSignal smooth_joint(const std::vector<double>& y, double sample_hz);

// The measured joints smoothed (smooth_joint), as a path and as rates.
struct MeasuredMotion {
  JointPath path{};
  std::array<std::vector<double>, kAxisCount> rate{};
};
MeasuredMotion smoothed_motion(const MeasuredRun& run);

// The joint path of predicted signals (e.g. to replay the payload on simulated joints).
JointPath signal_path(const RunSignals& signals, double sample_hz);

// RMS of the swing sensor noise, estimated from the scatter of the measured swing about its local
// quadratic fit (corrected for the fit's own share of the noise); rad.
double swing_noise_rms_rad(const MeasuredRun& run);

// Per axis, the RMS by which a model that is right would still miss the measured joint: the
// joint's scatter about the same local quadratic fit (the logger's jitter times the joint rate,
// noise), the quantization its smallest step implies (step / sqrt 12) and the RMS joint rate
// times half a sample period (a channel read anywhere within its row: the logger's skew); in
// each axis' SI unit (rad, m). 0 for an axis whose log never changes.
std::array<double, kAxisCount> joint_floor_rms_si(const MeasuredRun& run);

// The payload step the diagnosis simulates with: the default 10 ms, smaller where a much faster
// motor or a much sharper coulomb friction needs servo sub-steps below a sixteenth of it
// (servo_stable_step_s).
double stable_step_s(const CraneModel& model);

}  // namespace swingfree
