// The sim-to-real gap diagnosis (docs/diagnosis.md): where the gap between a nominal model and
// measured runs lies, which unmodelled effect causes it, and how far it shrinks on runs not used
// to fit it.
//
// Steps: (1) stage analysis of the nominal model (diagnosis_stages.hpp); (2) forward selection on
// several tracks: the verdict's on every run and one per fold on the fold's training runs alone.
// Each track screens the effect library on its runs, every candidate fitted against the stage it
// acts on (actuator candidates on the joint rates, payload and sensor candidates on the swing
// replayed from the measured joints) and scored by the share of the gap it removes there; (3) the
// folds' choices predict their held-out runs on the full chain (commands -> swing), which is the
// held-out figure: no fit behind it saw the run; (4) the verdict's choice is kept while that
// figure shrinks significantly, up to max_effects; (5) what the selected effects leave is
// "unexplained" when it is large, a fit sits on its bounds, or the free swing after the commands
// keeps a motion the calibrated model's pendulum does not have.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "swingfree/diagnose/diagnosis_effects.hpp"
#include "swingfree/diagnose/diagnosis_run.hpp"
#include "swingfree/diagnose/diagnosis_stages.hpp"
#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/units.hpp"

namespace swingfree {

// How the runs are split for scoring, how many effects may be kept, and the fit budgets.
struct DiagnosisOptions {
  // Indices of the runs held out for scoring; empty: leave-one-run-out over every run.
  std::vector<std::size_t> holdout{};
  int max_effects{3};            // forward selection stops after this many effects
  // Candidates per round that get a full fit on each track, and held-out figures of their own
  // (the verdict's best).
  int screened_per_round{3};
  int fit_evaluations{25};   // NLopt evaluations of a full fit (from its quick fit)
  int quick_evaluations{8};  // ... of a quick fit (from its start grid), every candidate
  // An effect is kept only when it shrinks the held-out RMS by at least this much (%) and the gap
  // above the sensor noise by at least min_excess_shrink_pct.
  double min_shrink_pct{10.0};
  double min_excess_shrink_pct{25.0};
  // There is no significant gap when the held-out RMS above the noise, sqrt(rms² − noise²), is
  // below this factor times the noise or below min_gap_rad. The floor keeps differences of
  // integration (another simulator of the same model) from being named as an effect.
  double min_gap_noise_factor{1.0};
  double min_gap_rad{deg_to_rad(0.03)};
  // The verdict is "unexplained" when the selected effects leave at least this share (%) of the
  // gap above the noise and what they leave is itself a significant gap (the thresholds above),
  // when none is selected although the gap is significant, or when a fitted
  // parameter the runs pin down sits on its bound: the library's nearest effect is then not the
  // cause.
  double max_unexplained_pct{30.0};
  // A compliance between the boom tip and the load that the model lacks counts when the swing it
  // explains in the held-out remainder is at least this factor times the sensor noise.
  double min_tip_compliance_noise_factor{0.5};
};

// A candidate scored in one round of forward selection.
struct CandidateScore {
  EffectCandidate candidate{};
  std::vector<double> values;  // fitted on every run, SI, one per candidate.params
  // Per parameter: false where the runs do not pin it down (the loss is flat around the fit).
  std::vector<bool> identified;
  double insample_rms_rad{0.0};  // full-chain swing RMS with the fit, on every run
  // Share (%) of the round's gap the candidate removes in its own stage (its group's share of the
  // localization times the part of the stage error it explains): in sample, the screening key,
  // and held out, the ranking key.
  double insample_gap_removed_pct{0.0};
  double heldout_gap_removed_pct{0.0};
  double heldout_rms_before_rad{0.0};  // held-out full-chain swing RMS of the round's base model
  // ... with this candidate added, fitted per fold without the fold's held-out runs. For a selected
  // effect: with each fold's own choice of its round (the procedure's held-out figure).
  double heldout_rms_after_rad{0.0};
  double shrink_pct{0.0};              // 100 (1 - after / before)
  // Candidates: share of held-out runs on which this one predicts best among the round's scored
  // ones. Selected effects: share of the folds whose own screening chose the same effect.
  double confidence{0.0};
  // What selecting the candidate adds to the model: the candidate fitted jointly with the effects
  // selected earlier in its stage group (the same axis' actuator, or payload + sensor), which are
  // re-fitted with it; params of the earlier effects first. Just the candidate when there are none.
  // `values` and the in-sample figures are of the verdict's track (every run).
  EffectCandidate group{};
  std::vector<double> group_values;
  bool heldout_scored{false};  // false: not among the best screened, no held-out figure
  bool significant{false};     // passes the options' significance thresholds
  std::string fit_status;      // NLopt's stopping reason of the all-runs fit
};

// One held-out split: the runs it scores and the model that predicts them, the nominal plus what
// the split's own selection chose and fitted on its training runs alone.
struct HeldOutFold {
  std::vector<std::size_t> heldout_runs;
  CraneModel calibrated_model{};
};

// Everything diagnose finds; api/diagnosis_json.hpp puts it on the wire.
struct DiagnosisReport {
  StageAnalysis nominal{};      // stage analysis of the nominal model on every run
  StageAnalysis calibrated{};   // ... of the calibrated model (the remainder and where it lies)
  std::vector<CandidateScore> candidates;  // first round, best first
  std::vector<CandidateScore> selected;    // kept by forward selection, in order
  CraneModel calibrated_model{};           // nominal + the selected effects (all-runs fits)
  std::vector<std::size_t> heldout_runs;   // indices of the runs that were scored held out
  std::vector<HeldOutFold> folds;          // per split, the model behind its held-out figures
  bool leave_one_out{true};
  double noise_rms_rad{0.0};               // estimated swing sensor noise
  double heldout_rms_before_rad{0.0};      // headline: nominal model, held-out full chain
  double heldout_rms_after_rad{0.0};       // headline: with the selected effects
  double heldout_shrink_pct{0.0};
  // Held-out full-chain joint RMS in units of the joints' floors (joint_floor_rms_si): a model
  // that is right leaves about 1.
  double heldout_joint_rms_before_floors{0.0};
  double heldout_joint_rms_after_floors{0.0};
  // Share (%) of the gap above the noise that the selected effects leave unexplained.
  double unexplained_pct{0.0};
  bool significant_gap{false};
  // RMS over the held-out runs (each with its fold's model) of the payload-stage remainder in the
  // free swing after the commands end, less what the model's own pendulum mode can take
  // (amplitude, phase, a small delay, an offset): above the noise, a mode the model lacks.
  double free_swing_off_mode_rad{0.0};
  // ... and it is a significant gap of its own (the test of significant_gap): the verdict is then
  // unexplained, in the payload stage after the commands end.
  bool free_swing_mode_missing{false};
  // The held-out payload-stage remainder (each run with its fold's model) regressed, over the
  // whole run, on a lag of the cable's top behind the rigid boom tip proportional to the tip's
  // acceleration (what a mode above the pendulum's adds below its frequency, e.g. an elastic boom
  // tip), after what the model's own mode and the replay's joint smoothing can be: the lag per
  // axis (slew, luff; s^2, positive when the cable's top lags) and the swing RMS it explains.
  std::array<double, 2> tip_compliance_s2{};
  double tip_compliance_swing_rad{0.0};
  // ... that swing is at least DiagnosisOptions::min_tip_compliance_noise_factor times the noise:
  // the verdict is then unexplained, in the payload stage during the motion.
  bool tip_compliance_missing{false};
  // The gap is not (fully) explained by the library (DiagnosisOptions::max_unexplained_pct,
  // free_swing_mode_missing, tip_compliance_missing); unexplained_where is the largest cell of
  // what remains with the selected effects (of the payload stage after the commands end, or
  // during the motion, when only the free swing's or the compliance's test finds the remainder).
  bool unexplained{false};
  GapCell unexplained_where{};
};

// Called with a short description of the step and the fraction done; return false to cancel
// (diagnose then throws DiagnosisCancelled).
using DiagnosisProgress = std::function<bool(const std::string& step, double fraction)>;

// Thrown by diagnose when the progress callback asks it to stop.
struct DiagnosisCancelled {};

// Every problem with the runs and options (validate_runs, plus holdout indices out of range or
// leaving no training run); empty when diagnose may run.
std::vector<RequestIssue> validate_diagnosis(const std::vector<MeasuredRun>& runs,
                                             const DiagnosisOptions& options);

// Diagnoses the runs against the nominal model. The input must pass validate_diagnosis
// (std::invalid_argument otherwise). Deterministic: same input, same report.
DiagnosisReport diagnose(const CraneModel& nominal, const std::vector<MeasuredRun>& runs,
                         const DiagnosisOptions& options = {},
                         const DiagnosisProgress& progress = {});

}  // namespace swingfree
