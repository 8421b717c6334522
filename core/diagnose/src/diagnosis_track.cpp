#include "diagnosis_track.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace swingfree::detail {

namespace {

std::vector<MeasuredRun> subset(const DiagnosisData& data, const std::vector<std::size_t>& use) {
  std::vector<MeasuredRun> out;
  for (std::size_t i : use) out.push_back((*data.runs)[i]);
  return out;
}

bool same_group(const EffectCandidate& a, const EffectCandidate& b) {
  return a.axis == b.axis;  // the same axis' actuator, or both payload / sensor
}

// The track's own first-round fit of a candidate, if any.
const std::vector<double>* first_round_fit(const Track& track, const EffectCandidate& c) {
  const std::string label = c.label();
  for (const CandidateScore& s : track.first_round) {
    if (s.candidate.label() == label) return &s.values;
  }
  return nullptr;
}

// The quick fit: a short polish from the best start of the grid, or in later rounds from the
// track's first-round fit if that is better. The grid alone is too coarse to rank a small offset
// or wind against its absence.
EffectFit quick_fit(const DiagnosisData& data, const Track& track, const EffectCandidate& c,
                    const TrackBudget& budget) {
  const EffectFit grid = fit_effect(data, track.model, track.model_key, c, track.train, nullptr, 0);
  const std::vector<double>* warm = first_round_fit(track, c);
  const EffectFit first =
      warm != nullptr ? fit_effect(data, track.model, track.model_key, c, track.train, warm, 0) : grid;
  const EffectFit& start = first.loss < grid.loss ? first : grid;
  return fit_effect(data, track.model, track.model_key, c, track.train, &start.values, budget.quick_evaluations);
}

// A limit the runs do not reach is not evidence of a limit: it keeps the model's own value where
// that is inside its range, else the end of the range where it never acts.
void unreached_limits_off(const Track& track, CandidateScore& s) {
  const std::vector<double> own = effect_values(s.candidate, track.model);
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    const EffectParam& p = s.candidate.params[i];
    if (!p.limit || s.identified[i]) continue;
    const bool inside = own[i] >= p.lo && own[i] <= p.hi;
    s.values[i] = inside ? own[i] : (p.hi > 0.0 ? p.hi : p.lo);
  }
}

// The candidate's fit, then (when the track selected effects of its stage group earlier) a joint
// polish of theirs and its parameters from there: effects of one stage share its error, and an
// effect fitted alone absorbs part of the next one's.
void fit_group(const DiagnosisData& data, const Track& track, const EffectFit& alone,
               int evaluations, CandidateScore& s) {
  s.group = s.candidate;
  s.group_values = alone.values;
  EffectCandidate merged = s.candidate;
  merged.params.clear();
  for (const CandidateScore& earlier : track.selected) {
    if (!same_group(earlier.candidate, s.candidate)) continue;
    merged.params.insert(merged.params.end(), earlier.candidate.params.begin(),
                         earlier.candidate.params.end());
  }
  if (merged.params.empty()) return;
  merged.params.insert(merged.params.end(), s.candidate.params.begin(), s.candidate.params.end());
  CraneModel start = track.model;
  apply_effect(s.candidate, alone.values, start);
  const std::vector<double> x0 = effect_values(merged, start);
  const EffectFit joint = fit_effect(data, track.model, track.model_key, merged, track.train, &x0, evaluations);
  if (!(joint.loss < alone.loss)) return;
  s.group = merged;
  s.group_values = joint.values;
  s.values.assign(joint.values.end() - s.candidate.params.size(), joint.values.end());
}

// The score of a fit: the share of the gap it removes in its own stage, its full-chain RMS.
CandidateScore scored(const DiagnosisData& data, const Track& track, const StageAnalysis& analysis,
                      const EffectCandidate& c, const EffectFit& fit) {
  CandidateScore s;
  s.candidate = c;
  s.values = fit.values;
  s.group = c;
  s.group_values = fit.values;
  s.fit_status = fit.status;
  CraneModel m = track.model;
  apply_effect(c, fit.values, m);
  s.insample_gap_removed_pct = removed_pct(group_share(analysis, c),
                                           stage_loss(data, track.model, c, track.train), fit.loss);
  return s;
}

// Completes a quick fit: polish, joint fit with the stage group, identification, figures.
CandidateScore complete(const DiagnosisData& data, const Track& track, const StageAnalysis& analysis,
                        const CandidateScore& quick, const TrackBudget& budget) {
  const EffectFit fit = fit_effect(data, track.model, track.model_key, quick.candidate, track.train, &quick.values,
                                   budget.fit_evaluations);
  CandidateScore s = scored(data, track, analysis, quick.candidate, fit);
  s.identified = identified_params(data, track.model, s.candidate, track.train, fit);
  unreached_limits_off(track, s);
  EffectFit settled = fit;
  settled.values = s.values;
  fit_group(data, track, settled, budget.fit_evaluations, s);
  CraneModel m = track.model;
  apply_effect(s.group, s.group_values, m);
  s.insample_gap_removed_pct =
      removed_pct(group_share(analysis, s.candidate), stage_loss(data, track.model, s.candidate, track.train),
                  stage_loss(data, m, s.candidate, track.train));
  double sse = 0.0;
  std::size_t n = 0;
  for (std::size_t i : track.train) {
    const RunLoss e = full_chain_error(data, m, i).swing;
    sse += e.sse;
    n += e.count;
  }
  s.insample_rms_rad = n == 0 ? 0.0 : std::sqrt(sse / n);
  return s;
}

// A candidate the screening did not fit (its stage group holds too little of the gap to rank
// among the best): the track model's own values, no gap removed.
CandidateScore unfitted(const Track& track, const EffectCandidate& c) {
  CandidateScore s;
  s.candidate = c;
  s.values = effect_values(c, track.model);
  s.group = c;
  s.group_values = s.values;
  s.fit_status = "NOT_FITTED";
  return s;
}

bool by_removed(const CandidateScore& a, const CandidateScore& b) {
  return a.insample_gap_removed_pct > b.insample_gap_removed_pct;
}

// Of two fits that remove the same gap (within kSameRemovalPct points), the one with fewer
// parameters ranks first: the runs cannot tell them apart, and the simpler one is the claim they
// support. E.g. in saturation a servo's amplifier bias moves both saturated speeds alike, which
// two free speed limits reproduce exactly.
constexpr double kSameRemovalPct = 0.1;

void prefer_fewer_params(std::vector<CandidateScore>& ranked) {
  for (bool swapped = true; swapped;) {
    swapped = false;
    for (std::size_t k = 1; k < ranked.size(); ++k) {
      const CandidateScore& ahead = ranked[k - 1];
      const CandidateScore& simpler = ranked[k];
      if (simpler.candidate.params.size() < ahead.candidate.params.size() &&
          simpler.insample_gap_removed_pct >= ahead.insample_gap_removed_pct - kSameRemovalPct) {
        std::swap(ranked[k - 1], ranked[k]);
        swapped = true;
      }
    }
  }
}

}  // namespace

double group_share(const StageAnalysis& a, const EffectCandidate& c) {
  double share = 0.0;
  for (const GapCell& cell : a.cells) {
    const bool in_group = c.axis ? cell.stage == Stage::actuator && cell.channel == axis_channel(*c.axis)
                                 : cell.stage != Stage::actuator;
    if (in_group) share += cell.share;
  }
  return share;
}

double removed_pct(double share, double before, double after) {
  return before > 0.0 && std::isfinite(after) ? 100.0 * share * (1.0 - after / before) : 0.0;
}

Track make_track(const DiagnosisData& data, const CraneModel& nominal,
                 std::vector<std::size_t> train) {
  Track t;
  t.train = std::move(train);
  t.model = nominal;
  t.remaining = effect_candidates(nominal, subset(data, t.train));
  return t;
}

std::vector<CandidateScore> screen_track(const DiagnosisData& data, const Track& track,
                                         const TrackBudget& budget) {
  const StageAnalysis analysis = analyze_stages(track.model, subset(data, track.train));
  const std::size_t full = std::min<std::size_t>(track.remaining.size(), std::max(1, budget.full_fits));
  // A candidate removes at most its stage group's share of the gap. Fitted in order of that
  // bound, the rest are left unfitted once `full` fits beat their bound: they could not be among
  // the best `full`, so the screening's choice is the same as with every candidate fitted.
  std::vector<std::size_t> order(track.remaining.size());
  std::vector<double> bound(order.size());
  for (std::size_t j = 0; j < order.size(); ++j) {
    order[j] = j;
    bound[j] = removed_pct(group_share(analysis, track.remaining[j]), 1.0, 0.0);
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bound[a] > bound[b]; });
  std::vector<CandidateScore> quick;
  std::vector<double> best_removed;  // the best `full` screening scores so far, best first
  for (std::size_t j : order) {
    const EffectCandidate& c = track.remaining[j];
    if (best_removed.size() == full && bound[j] <= best_removed.back()) {
      quick.push_back(unfitted(track, c));
      continue;
    }
    quick.push_back(scored(data, track, analysis, c, quick_fit(data, track, c, budget)));
    best_removed.push_back(quick.back().insample_gap_removed_pct);
    std::sort(best_removed.begin(), best_removed.end(), std::greater<>());
    if (best_removed.size() > full) best_removed.pop_back();
  }
  std::stable_sort(quick.begin(), quick.end(), by_removed);
  std::vector<CandidateScore> out;
  for (std::size_t j = 0; j < full; ++j) out.push_back(complete(data, track, analysis, quick[j], budget));
  std::stable_sort(out.begin(), out.end(), by_removed);
  prefer_fewer_params(out);
  out.insert(out.end(), quick.begin() + full, quick.end());
  return out;
}

CandidateScore fit_on_track(const DiagnosisData& data, const Track& track,
                            const EffectCandidate& c, const TrackBudget& budget) {
  const StageAnalysis analysis = analyze_stages(track.model, subset(data, track.train));
  const CandidateScore quick = scored(data, track, analysis, c, quick_fit(data, track, c, budget));
  return complete(data, track, analysis, quick, budget);
}

void keep_on_track(const CandidateScore& s, Track& track) {
  apply_effect(s.group, s.group_values, track.model);
  track.model_key += effect_key(s.group, s.group_values) + "; ";
  if (s.group.params.size() != s.candidate.params.size()) {
    std::size_t offset = 0;
    for (CandidateScore& earlier : track.selected) {
      if (!same_group(earlier.candidate, s.candidate)) continue;
      for (double& v : earlier.values) v = s.group_values[offset++];
    }
  }
  track.selected.push_back(s);
  const std::string label = s.candidate.label();
  track.remaining.erase(std::remove_if(track.remaining.begin(), track.remaining.end(),
                                       [&](const EffectCandidate& c) { return c.label() == label; }),
                        track.remaining.end());
}

}  // namespace swingfree::detail
