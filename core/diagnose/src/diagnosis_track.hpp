// One line of forward selection over a subset of the runs (private to the diagnosis). The
// verdict's track fits on every run; each fold's track on the fold's training runs only, its
// candidates' bounds included, so that what a fold selects and fits never saw its held-out runs.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "diagnosis_fit.hpp"
#include "swingfree/diagnose/diagnosis.hpp"

namespace swingfree::detail {

struct Track {
  std::vector<std::size_t> train;  // indices of the runs it fits on
  CraneModel model{};              // the nominal model with the effects selected so far
  std::string model_key;           // ... named: the effects applied to the nominal and their values
  std::vector<CandidateScore> selected;
  std::vector<EffectCandidate> remaining;   // candidates not yet selected
  std::vector<CandidateScore> first_round;  // its own first-round fits: later rounds' warm starts
};

struct TrackBudget {
  int fit_evaluations{25};   // polish of a full fit
  int quick_evaluations{8};  // polish of a quick fit
  int full_fits{3};          // candidates per round that get a full fit
};

// A new track on the runs `train`: the nominal model and its candidates, bounded by those runs.
Track make_track(const DiagnosisData& data, const CraneModel& nominal,
                 std::vector<std::size_t> train);

// Screens every remaining candidate on the track's runs: a quick fit of each (a short polish from
// the best of its start grid and, in later rounds, the track's first-round fit) scored by the
// share of the gap it removes in its own stage; the best budget.full_fits are polished, fitted
// jointly with the earlier effects of their stage group and scored again. Candidates are fitted
// in order of their stage group's share of the gap, which bounds what they can remove; once that
// many fits beat a candidate's bound it is left unfitted ("NOT_FITTED", the model's own values,
// nothing removed): it could not have been among the best. Returns every candidate, the fully
// fitted ones first, each part best first.
std::vector<CandidateScore> screen_track(const DiagnosisData& data, const Track& track,
                                         const TrackBudget& budget);

// A full fit of one candidate on the track's runs (start grid, polish, joint fit with its stage
// group), scored as screen_track scores.
CandidateScore fit_on_track(const DiagnosisData& data, const Track& track,
                            const EffectCandidate& c, const TrackBudget& budget);

// Adds a screened candidate to the track: its group's values into the model, the re-fitted
// values of the group's earlier effects into their entries, the candidate out of `remaining`.
void keep_on_track(const CandidateScore& s, Track& track);

// Share of a stage analysis' gap in the stage group a candidate is fitted on: its axis' actuator
// cells, or every payload and sensor cell.
double group_share(const StageAnalysis& a, const EffectCandidate& c);

// Share (%) of the whole gap removed by cutting a stage group's loss from before to after, the
// group holding `share` of the gap.
double removed_pct(double share, double before, double after);

}  // namespace swingfree::detail
