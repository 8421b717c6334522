#include "swingfree/diagnose/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

#include "diagnosis_fit.hpp"
#include "diagnosis_free_swing.hpp"
#include "diagnosis_tip_compliance.hpp"
#include "diagnosis_track.hpp"

namespace swingfree {

namespace {

// A training / held-out split of the runs.
struct Fold {
  std::vector<std::size_t> train;
  std::vector<std::size_t> test;
};

std::vector<Fold> make_folds(std::size_t n_runs, const std::vector<std::size_t>& holdout) {
  std::vector<Fold> folds;
  if (holdout.empty()) {
    for (std::size_t i = 0; i < n_runs; ++i) {
      Fold f;
      for (std::size_t j = 0; j < n_runs; ++j) (j == i ? f.test : f.train).push_back(j);
      folds.push_back(f);
    }
    return folds;
  }
  Fold f;
  for (std::size_t j = 0; j < n_runs; ++j) {
    const bool held = std::find(holdout.begin(), holdout.end(), j) != holdout.end();
    (held ? f.test : f.train).push_back(j);
  }
  folds.push_back(f);
  return folds;
}

double excess_rms(double rms, double noise) {
  return std::sqrt(std::max(0.0, rms * rms - noise * noise));
}

double shrink_pct(double before, double after) {
  return before > 0.0 ? 100.0 * (1.0 - after / before) : 0.0;
}

// A held-out error: the swing's RMS and the joints' RMS in units of their floors.
struct Gap {
  double swing_rad{0.0};
  double joint_floors{0.0};
};

double rms(const detail::RunLoss& l) { return l.count == 0 ? 0.0 : std::sqrt(l.sse / l.count); }

Gap pooled_rms(const std::vector<detail::ChainError>& errors) {
  detail::ChainError sum;
  for (const auto& e : errors) {
    sum.swing.sse += e.swing.sse;
    sum.swing.count += e.swing.count;
    sum.joint_floors.sse += e.joint_floors.sse;
    sum.joint_floors.count += e.joint_floors.count;
  }
  return {rms(sum.swing), rms(sum.joint_floors)};
}

// A fitted parameter that the runs pin down at (within 1 % of its range of) a bound of its
// range: the truth lies beyond what the effect can be. A bound at zero is physical (no delay,
// no lag, no dead-zone), not the end of a range.
bool on_a_bound(const CandidateScore& s) {
  for (std::size_t i = 0; i < s.values.size(); ++i) {
    const EffectParam& p = s.candidate.params[i];
    const double margin = 0.01 * (p.hi - p.lo);
    const bool identified = i >= s.identified.size() || s.identified[i];
    const bool at_lo = p.lo != 0.0 && s.values[i] <= p.lo + margin;
    const bool at_hi = p.hi != 0.0 && s.values[i] >= p.hi - margin;
    if (identified && (at_lo || at_hi)) return true;
  }
  return false;
}

const EffectCandidate* find_candidate(const std::vector<EffectCandidate>& list,
                                      const std::string& label) {
  for (const EffectCandidate& c : list) {
    if (c.label() == label) return &c;
  }
  return nullptr;
}

// The diagnosis as cross-validated forward selection. The verdict's track selects on every run.
// Every fold runs the same selection on its training runs alone (screening, fits and the
// candidates' bounds), and its held-out runs are scored with what it selected: so every figure
// called held-out comes from fits that never saw the run. Each round the verdict's best candidate
// is kept while the folds' selections, pooled over the held-out runs, shrink the error
// significantly.
class Diagnoser {
 public:
  Diagnoser(const CraneModel& nominal, const std::vector<MeasuredRun>& runs,
            const DiagnosisOptions& options, const DiagnosisProgress& progress)
      : nominal_(nominal),
        runs_(runs),
        options_(options),
        progress_(progress),
        data_(detail::make_diagnosis_data(runs)),
        folds_(make_folds(runs.size(), options.holdout)),
        budget_{options.fit_evaluations, options.quick_evaluations, options.screened_per_round} {}

  DiagnosisReport run() {
    DiagnosisReport report = start_report();
    std::vector<std::size_t> all(runs_.size());
    std::iota(all.begin(), all.end(), 0);
    tracks_.push_back(detail::make_track(data_, nominal_, all));
    for (const Fold& f : folds_) tracks_.push_back(detail::make_track(data_, nominal_, f.train));

    const Gap before = heldout_rms();
    report.heldout_rms_before_rad = before.swing_rad;
    report.heldout_joint_rms_before_floors = before.joint_floors;
    report.significant_gap = gap_significant(before);
    Gap current = before;
    const int rounds = report.significant_gap ? options_.max_effects : 1;
    rounds_ = rounds;
    // An effect that is not significant alone is kept on trial for one round: two effects of one
    // stage (a saturation and a delay) may each explain little of the full chain without the other.
    std::optional<Trial> trial;
    for (round_ = 0; round_ < rounds && !verdict().remaining.empty(); ++round_) {
      std::vector<CandidateScore> scores = screen_verdict();
      const std::vector<CandidateScore> fold_best = screen_folds();
      if (fold_best.empty()) break;
      score_candidates(scores, current);
      if (round_ == 0) report.candidates = scores;
      if (!report.significant_gap) break;
      // The procedure's held-out figure: each fold scored with its own selection.
      CandidateScore best = scores.front();
      const Gap after = heldout_rms(&fold_best);
      best.heldout_rms_before_rad = current.swing_rad;
      best.heldout_rms_after_rad = after.swing_rad;
      best.shrink_pct = shrink_pct(current.swing_rad, after.swing_rad);
      best.confidence = fold_agreement(best, fold_best);
      best.significant = significant(trial ? trial->rms_before : current, after);
      if (!best.significant && (trial || round_ + 1 >= rounds)) break;
      if (!best.significant) {
        trial = Trial{tracks_, current};
      } else if (trial) {
        verdict().selected.back().significant = true;
        trial.reset();
      }
      keep(best, fold_best);
      current = after;
      // Nothing left above the noise: no further effect could be told from it.
      if (!gap_significant(current)) break;
    }
    // A trial that no second effect confirmed is dropped.
    if (trial) {
      tracks_ = std::move(trial->tracks);
      current = trial->rms_before;
    }
    report.selected = verdict().selected;
    return finish_report(std::move(report), before, current);
  }

 private:
  // The state before an effect kept on trial.
  struct Trial {
    std::vector<detail::Track> tracks;
    Gap rms_before;
  };

  detail::Track& verdict() { return tracks_.front(); }

  DiagnosisReport start_report() {
    DiagnosisReport report;
    report.leave_one_out = options_.holdout.empty();
    for (const Fold& f : folds_) {
      report.heldout_runs.insert(report.heldout_runs.end(), f.test.begin(), f.test.end());
    }
    std::sort(report.heldout_runs.begin(), report.heldout_runs.end());
    double noise_sq = 0.0;
    for (const MeasuredRun& r : runs_) noise_sq += std::pow(swing_noise_rms_rad(r), 2);
    noise_ = std::sqrt(noise_sq / runs_.size());
    report.noise_rms_rad = noise_;
    tell("stage analysis", 0.0);
    report.nominal = analyze_stages(nominal_, runs_);
    return report;
  }

  DiagnosisReport finish_report(DiagnosisReport report, Gap before, Gap current) {
    report.calibrated_model = verdict().model;
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      report.folds.push_back({folds_[f].test, tracks_[f + 1].model});
    }
    report.heldout_rms_after_rad = current.swing_rad;
    report.heldout_joint_rms_after_floors = current.joint_floors;
    report.heldout_shrink_pct = shrink_pct(before.swing_rad, current.swing_rad);
    report.unexplained_pct = report.significant_gap ? unexplained_pct(before, current) : 0.0;
    tell("stage analysis of the calibrated model", 0.99);
    report.calibrated = analyze_stages(report.calibrated_model, runs_);
    // A remainder that cannot be told from the noise (the test that ends forward selection) is
    // not an unexplained gap, whatever its share of a small gap.
    const bool large_remainder = report.unexplained_pct >= options_.max_unexplained_pct &&
                                 gap_significant(current);
    report.free_swing_off_mode_rad = heldout_free_swing_off_mode();
    // A mode the calibrated model lacks swings on after the commands end.
    report.free_swing_mode_missing =
        swing_gap_significant(excess_rms(report.free_swing_off_mode_rad, noise_));
    const detail::TipCompliance compliance = heldout_tip_compliance();
    report.tip_compliance_s2 = compliance.compliance_s2;
    report.tip_compliance_swing_rad = compliance.swing_rms_rad;
    // White noise gives two columns fitted over thousands of samples a few hundredths of its RMS;
    // what a right model still misses (its own mode's amplitude and phase, the joints'
    // smoothing) is taken out before the fit.
    report.tip_compliance_missing =
        compliance.swing_rms_rad >= options_.min_tip_compliance_noise_factor * noise_;
    const bool foreign_mode = report.free_swing_mode_missing || report.tip_compliance_missing;
    report.unexplained = report.significant_gap &&
                         (report.selected.empty() || large_remainder || foreign_mode ||
                          std::any_of(report.selected.begin(), report.selected.end(), on_a_bound));
    if (report.unexplained) {
      const bool after_commands = report.free_swing_mode_missing;
      report.unexplained_where =
          large_remainder || !foreign_mode
              ? report.calibrated.where()
              : largest_payload_cell(report.calibrated, [after_commands](Phase p) {
                  return (p == Phase::residual) == after_commands;
                });
    }
    return report;
  }

  // The compliance fitted to every held-out run's remainder, each with its fold's model, and
  // scored on runs it was not fitted on. An explicit split may hold out a single run, too few for
  // that: its training runs join, with the split's model (the compliance is none of its effects).
  detail::TipCompliance heldout_tip_compliance() const {
    std::vector<detail::TipComplianceSums> sums;
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      std::vector<std::size_t> scored = folds_[f].test;
      if (!options_.holdout.empty()) {
        scored.insert(scored.end(), folds_[f].train.begin(), folds_[f].train.end());
      }
      for (std::size_t i : scored) {
        sums.push_back(detail::tip_compliance_sums(tracks_[f + 1].model, runs_[i]));
      }
    }
    return detail::fit_tip_compliance(sums);
  }

  // RMS of the held-out runs' free-swing remainder off the mode of their fold's model.
  double heldout_free_swing_off_mode() const {
    detail::FreeSwingRemainder sum;
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      for (std::size_t i : folds_[f].test) {
        const detail::FreeSwingRemainder r =
            detail::free_swing_remainder(tracks_[f + 1].model, runs_[i]);
        sum.sse_rad2 += r.sse_rad2;
        sum.count += r.count;
      }
    }
    return sum.count == 0 ? 0.0 : std::sqrt(sum.sse_rad2 / sum.count);
  }

  // Where a test for a mode the model lacks looks: the payload stage in the phases it tests (after
  // the commands end, or during the motion), its largest cell.
  template <class PhaseTest>
  static GapCell largest_payload_cell(const StageAnalysis& a, PhaseTest tested) {
    GapCell best;
    best.stage = Stage::payload;
    best.channel = Channel::swing_tangential;
    best.phase = tested(Phase::residual) ? Phase::residual : Phase::coast;
    for (const GapCell& c : a.cells) {
      if (c.stage == Stage::payload && tested(c.phase) && c.share > best.share) best = c;
    }
    return best;
  }

  // Held-out RMS of each fold's model (plus, when given, the fold's candidate) on its test runs.
  Gap heldout_rms(const std::vector<CandidateScore>* fold_add = nullptr) const {
    std::vector<detail::ChainError> errors;
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      CraneModel m = tracks_[f + 1].model;
      if (fold_add != nullptr) apply_effect((*fold_add)[f].group, (*fold_add)[f].group_values, m);
      for (std::size_t i : folds_[f].test) errors.push_back(detail::full_chain_error(data_, m, i));
    }
    return pooled_rms(errors);
  }

  std::vector<CandidateScore> screen_verdict() {
    tell("screening on every run", progress_fraction(0.0));
    std::vector<CandidateScore> scores = detail::screen_track(data_, verdict(), budget_);
    if (round_ == 0) verdict().first_round = scores;
    return scores;
  }

  // Each fold's best candidate of the round, screened on its training runs alone.
  std::vector<CandidateScore> screen_folds() {
    std::vector<CandidateScore> best;
    fold_scores_.clear();
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      detail::Track& t = tracks_[f + 1];
      tell("screening without held-out set " + std::to_string(f + 1),
           progress_fraction(0.3 + 0.5 * f / folds_.size()));
      if (t.remaining.empty()) return {};
      std::vector<CandidateScore> scores = detail::screen_track(data_, t, budget_);
      if (round_ == 0) t.first_round = scores;
      best.push_back(scores.front());
      fold_scores_.push_back(std::move(scores));
    }
    return best;
  }

  // Held-out figures of the verdict's best few candidates, each fitted per fold on the fold's
  // training runs (a figure of the candidate, given that it was chosen), and their confidence:
  // on how many held-out runs each removes the largest share of the gap.
  void score_candidates(std::vector<CandidateScore>& scores, Gap before) {
    const std::size_t scored = std::min<std::size_t>(scores.size(), std::max(1, budget_.full_fits));
    std::vector<std::vector<double>> removed(scored, std::vector<double>(runs_.size(), 0.0));
    for (std::size_t j = 0; j < scored; ++j) {
      tell("held-out scoring of " + scores[j].candidate.label(),
           progress_fraction(0.8 + 0.2 * j / scored));
      score_candidate(scores[j], before, removed[j]);
    }
    std::vector<double> wins(scored, 0.0);
    std::size_t tested = 0;
    for (const Fold& f : folds_) {
      for (std::size_t i : f.test) {
        std::size_t winner = 0;
        for (std::size_t j = 1; j < scored; ++j) {
          if (removed[j][i] > removed[winner][i]) winner = j;
        }
        wins[winner] += 1.0;
        ++tested;
      }
    }
    for (std::size_t j = 0; j < scored; ++j) scores[j].confidence = wins[j] / std::max<std::size_t>(1, tested);
  }

  void score_candidate(CandidateScore& s, Gap before, std::vector<double>& removed_per_run) {
    std::vector<detail::ChainError> errors;
    double stage_before = 0.0, stage_after = 0.0;
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      const detail::Track& t = tracks_[f + 1];
      const CandidateScore fit = fold_fit(f, s.candidate);
      CraneModel m = t.model;
      apply_effect(fit.group, fit.group_values, m);
      const double share = detail::group_share(analyze_stages(t.model, fold_test_runs(f)), s.candidate);
      for (std::size_t i : folds_[f].test) {
        const double b = detail::stage_loss(data_, t.model, s.candidate, {i});
        const double a = detail::stage_loss(data_, m, s.candidate, {i});
        stage_before += share * b;
        stage_after += share * a;
        removed_per_run[i] = detail::removed_pct(share, b, a);
        errors.push_back(detail::full_chain_error(data_, m, i));
      }
    }
    s.heldout_gap_removed_pct = detail::removed_pct(1.0, stage_before, stage_after);
    s.heldout_scored = true;
    const Gap after = pooled_rms(errors);
    s.heldout_rms_before_rad = before.swing_rad;
    s.heldout_rms_after_rad = after.swing_rad;
    s.shrink_pct = shrink_pct(before.swing_rad, after.swing_rad);
    s.significant = significant(before, after);
  }

  // Fold f's full fit of a candidate: from its own screening when it got one there, else fitted
  // now on its training runs (with the fold's bounds). No effect when the fold has selected it.
  CandidateScore fold_fit(std::size_t f, const EffectCandidate& c) const {
    const std::string label = c.label();
    for (const CandidateScore& s : fold_scores_[f]) {
      if (s.candidate.label() == label && !s.identified.empty()) return s;
    }
    const detail::Track& t = tracks_[f + 1];
    const EffectCandidate* own = find_candidate(t.remaining, label);
    if (own == nullptr) {
      CandidateScore none;
      none.group = c;
      none.group_values = effect_values(c, t.model);
      return none;
    }
    return detail::fit_on_track(data_, t, *own, budget_);
  }

  std::vector<MeasuredRun> fold_test_runs(std::size_t f) const {
    std::vector<MeasuredRun> out;
    for (std::size_t i : folds_[f].test) out.push_back(runs_[i]);
    return out;
  }

  // Share of the folds that selected the verdict's candidate.
  static double fold_agreement(const CandidateScore& best,
                               const std::vector<CandidateScore>& fold_best) {
    const std::string label = best.candidate.label();
    double same = 0.0;
    for (const CandidateScore& s : fold_best) same += s.candidate.label() == label;
    return same / std::max<std::size_t>(1, fold_best.size());
  }

  void keep(const CandidateScore& best, const std::vector<CandidateScore>& fold_best) {
    detail::keep_on_track(best, verdict());
    for (std::size_t f = 0; f < folds_.size(); ++f) detail::keep_on_track(fold_best[f], tracks_[f + 1]);
  }

  // An effect is significant when it shrinks a significant gap of the swing or of the joints (in
  // units of their floors, a noise of 1) by the held-out test.
  bool significant(Gap before, Gap after) const {
    const bool swing = swing_gap_significant(excess_rms(before.swing_rad, noise_)) &&
                       shrinks(before.swing_rad, after.swing_rad, noise_);
    const bool joints = joint_gap_significant(before.joint_floors) &&
                        shrinks(before.joint_floors, after.joint_floors, 1.0);
    return swing || joints;
  }

  bool shrinks(double before, double after, double noise) const {
    const double excess_shrink = shrink_pct(excess_rms(before, noise), excess_rms(after, noise));
    return shrink_pct(before, after) >= options_.min_shrink_pct &&
           excess_shrink >= options_.min_excess_shrink_pct;
  }

  bool gap_significant(Gap g) const {
    return swing_gap_significant(excess_rms(g.swing_rad, noise_)) ||
           joint_gap_significant(g.joint_floors);
  }

  bool swing_gap_significant(double excess_rad) const {
    return excess_rad > options_.min_gap_noise_factor * noise_ && excess_rad > options_.min_gap_rad;
  }

  bool joint_gap_significant(double rms_floors) const {
    return excess_rms(rms_floors, 1.0) > options_.min_gap_noise_factor;
  }

  // The largest share (%) of a channel's significant gap above its noise that `after` leaves.
  double unexplained_pct(Gap before, Gap after) const {
    double share = 0.0;
    if (swing_gap_significant(excess_rms(before.swing_rad, noise_))) {
      share = excess_rms(after.swing_rad, noise_) / excess_rms(before.swing_rad, noise_);
    }
    if (joint_gap_significant(before.joint_floors)) {
      share = std::max(share, excess_rms(after.joint_floors, 1.0) /
                                  excess_rms(before.joint_floors, 1.0));
    }
    return 100.0 * std::min(1.0, share);
  }

  void tell(const std::string& step, double fraction) const {
    if (progress_ && !progress_(step, fraction)) throw DiagnosisCancelled{};
  }

  double progress_fraction(double within_round) const {
    return (round_ + within_round) / std::max(1, rounds_) * 0.95;
  }

  const CraneModel& nominal_;
  const std::vector<MeasuredRun>& runs_;
  const DiagnosisOptions& options_;
  const DiagnosisProgress& progress_;
  detail::DiagnosisData data_;
  std::vector<Fold> folds_;
  detail::TrackBudget budget_;
  std::vector<detail::Track> tracks_;  // the verdict's, then one per fold
  std::vector<std::vector<CandidateScore>> fold_scores_;  // this round's screening per fold
  double noise_{0.0};
  int round_{0};
  int rounds_{1};
};

}  // namespace

std::vector<RequestIssue> validate_diagnosis(const std::vector<MeasuredRun>& runs,
                                             const DiagnosisOptions& options) {
  std::vector<RequestIssue> out = validate_runs(runs);
  for (std::size_t i = 0; i < options.holdout.size(); ++i) {
    if (options.holdout[i] >= runs.size()) {
      out.push_back({"holdout[" + std::to_string(i) + "]",
                     "refers to run " + std::to_string(options.holdout[i]) + " of " +
                         std::to_string(runs.size())});
    }
  }
  if (!options.holdout.empty()) {
    std::vector<std::size_t> h = options.holdout;
    std::sort(h.begin(), h.end());
    h.erase(std::unique(h.begin(), h.end()), h.end());
    if (h.size() >= runs.size()) {
      out.push_back({"holdout", "every run is held out: none is left to fit the effects on"});
    }
  }
  if (options.max_effects < 0) out.push_back({"max_effects", "must be >= 0"});
  return out;
}

DiagnosisReport diagnose(const CraneModel& nominal, const std::vector<MeasuredRun>& runs,
                         const DiagnosisOptions& options, const DiagnosisProgress& progress) {
  const std::vector<RequestIssue> issues = validate_diagnosis(runs, options);
  if (!issues.empty()) {
    throw std::invalid_argument("diagnose: " + issues.front().field + ": " +
                                issues.front().message);
  }
  return Diagnoser(nominal, runs, options, progress).run();
}

}  // namespace swingfree
