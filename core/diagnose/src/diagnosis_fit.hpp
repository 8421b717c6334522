// Fitting one effect candidate's parameters (bounded NLopt over the unit box) against the stage
// it acts on, and the full-chain swing and joint error that scores a model on a run.
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "swingfree/diagnose/diagnosis_effects.hpp"
#include "swingfree/diagnose/diagnosis_run.hpp"

namespace swingfree::detail {

// A model's squared stage error on one run, summed, and the number of terms.
struct RunLoss {
  double sse{0.0};
  std::size_t count{0};
};

// The runs and what is derived from them once.
struct DiagnosisData {
  const std::vector<MeasuredRun>* runs{nullptr};
  std::vector<MeasuredMotion> motion;  // smoothed measured joints, per run
  std::vector<std::array<double, kAxisCount>> joint_floor;  // joint_floor_rms_si, per run
  // Stage losses of start-grid points per run, shared by the tracks: a point of a candidate on
  // the same base model (the same effects at the same values) is simulated once per run, whatever
  // tracks' training runs hold that run. Keyed by base model, candidate, values and run.
  mutable std::unordered_map<std::string, RunLoss> grid_losses;
};

DiagnosisData make_diagnosis_data(const std::vector<MeasuredRun>& runs);

// Mean squared error of a model on the stage a candidate acts on, over the runs `use`: the
// candidate axis' joint rate (actuator; simulated and measured joints smoothed alike, so that an
// error stays where it arises instead of accumulating in the position), or both swing channels
// replayed from the measured joints (payload, sensor). HUGE_VAL when the model diverges.
double stage_loss(const DiagnosisData& data, const CraneModel& model, const EffectCandidate& c,
                  const std::vector<std::size_t>& use);

struct EffectFit {
  std::vector<double> values;  // SI, one per param
  double loss{0.0};
  std::string status;  // NLopt's stopping reason
};

// Fits the candidate on top of `base` over the runs `use`. Without a warm start: a start grid in
// the parameter box (plus the base model's own values where inside), then a local polish of the
// best point; with one: a polish from it. With evaluations <= 0 no polish: the best start.
// `base_key` names the base model's effects and values (Track::model_key): the start grid's
// losses are kept per run under it in data.grid_losses.
EffectFit fit_effect(const DiagnosisData& data, const CraneModel& base, const std::string& base_key,
                     const EffectCandidate& c, const std::vector<std::size_t>& use,
                     const std::vector<double>* warm_start, int evaluations);

// The key of a candidate's values on a base model (exact: the values' bits).
std::string effect_key(const EffectCandidate& c, const std::vector<double>& values);

// Per parameter of a fit: whether the runs pin it down. A parameter is unidentified when moving
// it by 5 % of its range either way changes the loss by less than 1 % (e.g. a speed limit the
// runs never reach in that direction).
std::vector<bool> identified_params(const DiagnosisData& data, const CraneModel& base,
                                    const EffectCandidate& c, const std::vector<std::size_t>& use,
                                    const EffectFit& fit);

// Full-chain error of a model on a run: the swing's squared error summed over both channels with
// its number of terms (2 per sample), and the joints' squared error in units of each axis' floor
// (DiagnosisData::joint_floor) summed over the axes with a floor, with its number of terms. A
// diverged run counts as an infinite error.
struct ChainError {
  RunLoss swing;
  RunLoss joint_floors;
};
ChainError full_chain_error(const DiagnosisData& data, const CraneModel& model, std::size_t run);

}  // namespace swingfree::detail
