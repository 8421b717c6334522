// Stage separation and localization of the sim-to-real gap (docs/diagnosis.md).
//
// The chain command -> joint servo -> joint motion -> payload swing -> sensor is cut where it is
// measured: the actuator stage is the nominal model driven by the measured commands, compared on
// the joints; the payload stage is the nominal payload driven by the *measured* joints, compared
// on the swing. Every gap is expressed in swing (rad) so the stages can be compared:
//   actuator, axis a: swing replayed on the simulated joints minus swing replayed on the simulated
//                     joints with axis a replaced by its measurement;
//   payload + sensor: swing replayed on the measured joints minus the measured swing; the part a
//                     constant offset and a common delay explain is the sensor's, the rest the
//                     payload's.
// Each stage's gap is split over phases of the command (accelerate / coast / decelerate /
// residual after the command ends): an actuator's by where its joint rate departs from the
// model, the payload's and sensor's by where their swing error lies.
#pragma once

#include <array>
#include <vector>

#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"

namespace swingfree {

// Where in the chain a gap arises: the joint drive, the payload, the swing sensor.
enum class Stage { actuator = 0, payload = 1, sensor = 2 };
// A measured signal: the three joints (the Axis values), then the two swing angles.
enum class Channel { slew = 0, luff = 1, hoist = 2, swing_tangential = 3, swing_radial = 4 };
// Part of a command: |rate| growing, holding, shrinking, and after the command ends.
enum class Phase { accelerate = 0, coast = 1, decelerate = 2, residual = 3 };
inline constexpr int kPhaseCount = 4;

// The report ids ("actuator", "swing_tangential", "coast", ...).
const char* stage_name(Stage s);
const char* channel_name(Channel c);
const char* phase_name(Phase p);
// The joint channel of an axis.
Channel axis_channel(Axis a);

// Phase of a command at each of n samples at t = k / sample_hz: accelerate while |rate| grows,
// decelerate while it shrinks, coast while it holds (also while it rests between moves), residual
// from end_s on (the end of this axis' command, or of all commands for the swing).
std::vector<Phase> command_phases(const RateProfile& profile, double end_s, double sample_hz,
                                  std::size_t n);

// Time after which every command of the run stays zero (s).
double commands_end_s(const JointCommands& commands);

// The axis whose command phases the swing channels are classified by: the moving axis whose
// command ends last (the first such axis on a tie); slew when no axis moves.
Axis primary_axis(const JointCommands& commands);

// One cell of the localization: a stage, a channel and a phase, with its share of the gap.
struct GapCell {
  Stage stage{Stage::actuator};
  Channel channel{Channel::slew};
  Phase phase{Phase::accelerate};
  double energy_rad2_s{0.0};  // integral of the squared swing gap, summed over runs and channels
  double share{0.0};          // energy / total energy of all cells (0 when there is no gap)
};

// RMS figures of one model on a set of runs.
struct GapFigures {
  std::array<double, kAxisCount> joint_rms{};  // actuator stage: rad, rad, m
  std::array<double, 2> payload_swing_rms_rad{};  // payload stage (replay): tangential, radial
  std::array<double, 2> full_swing_rms_rad{};     // full chain: tangential, radial
  double full_chain_rms_rad{0.0};  // full chain over both swing channels
};

struct StageAnalysis {
  // Every cell, ordered stage, channel, phase: actuator x {slew, luff, hoist}, then payload and
  // sensor x {swing_tangential, swing_radial}, each x the four phases.
  std::vector<GapCell> cells;
  GapFigures figures{};
  bool completed{true};  // false when the model diverged on a run
  // The cell with the largest share.
  const GapCell& where() const;
  // Sum of the shares of a stage's cells.
  double stage_share(Stage s) const;
};

// The stage analysis of a model on runs (the runs must pass validate_runs).
StageAnalysis analyze_stages(const CraneModel& model, const std::vector<MeasuredRun>& runs);

}  // namespace swingfree
