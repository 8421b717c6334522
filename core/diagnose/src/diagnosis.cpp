#include "swingfree/diagnose/diagnosis.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "diagnosis_fit.hpp"

namespace swingfree {

namespace {

using detail::DiagnosisData;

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

// Share (%) of the whole gap removed by cutting a stage group's loss from before to after, the
// group holding `share` of the gap.
double removed_pct(double share, double before, double after) {
  return before > 0.0 && std::isfinite(after) ? 100.0 * share * (1.0 - after / before) : 0.0;
}

// The state forward selection carries from round to round: the model on all runs and, per fold,
// the model fitted without the fold's held-out runs.
struct SelectionBase {
  CraneModel all;
  std::vector<CraneModel> fold;
};

// Held-out squared error per run (runs not held out stay 0) of each fold's model.
std::vector<detail::SwingError> heldout_errors(const std::vector<MeasuredRun>& runs,
                                               const std::vector<Fold>& folds,
                                               const std::vector<CraneModel>& fold_models) {
  std::vector<detail::SwingError> out(runs.size());
  for (std::size_t f = 0; f < folds.size(); ++f) {
    for (std::size_t i : folds[f].test) out[i] = detail::full_chain_error(fold_models[f], runs[i]);
  }
  return out;
}

double pooled_rms(const std::vector<detail::SwingError>& errors) {
  double sse = 0.0;
  std::size_t n = 0;
  for (const auto& e : errors) {
    sse += e.sse;
    n += e.count;
  }
  return n == 0 ? 0.0 : std::sqrt(sse / n);
}

class Diagnoser {
 public:
  Diagnoser(const CraneModel& nominal, const std::vector<MeasuredRun>& runs,
            const DiagnosisOptions& options, const DiagnosisProgress& progress)
      : nominal_(nominal),
        runs_(runs),
        options_(options),
        progress_(progress),
        data_(detail::make_diagnosis_data(runs)),
        folds_(make_folds(runs.size(), options.holdout)) {
    all_.resize(runs.size());
    std::iota(all_.begin(), all_.end(), 0);
  }

  DiagnosisReport run() {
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

    SelectionBase base{nominal_, std::vector<CraneModel>(folds_.size(), nominal_)};
    std::vector<detail::SwingError> base_errors = heldout_errors(runs_, folds_, base.fold);
    const double before = pooled_rms(base_errors);
    report.heldout_rms_before_rad = before;
    const double excess_before = excess_rms(before, noise_);
    report.significant_gap = gap_significant(excess_before);

    std::vector<EffectCandidate> remaining = effect_candidates(nominal_, runs_);
    double current = before;
    const int rounds = report.significant_gap ? options_.max_effects : 1;
    for (int round = 0; round < rounds && !remaining.empty(); ++round) {
      round_ = round;
      rounds_ = rounds;
      std::vector<std::vector<CraneModel>> fold_models;
      std::vector<CandidateScore> scores =
          score_round(base, remaining, base_errors, current, &fold_models);
      if (round == 0) report.candidates = scores;
      const CandidateScore& best = scores.front();
      if (!report.significant_gap || !best.significant) break;

      // Keep the best: its all-runs fit for the calibrated model (with the re-fitted values of
      // the earlier effects of its group), its fold fits for scoring.
      apply_effect(best.group, best.group_values, base.all);
      refresh_selected(best, report.selected);
      base.fold = fold_models.front();
      base_errors = heldout_errors(runs_, folds_, base.fold);
      current = best.heldout_rms_after_rad;
      report.selected.push_back(best);
      warm_ = &report.candidates;
      selected_ = &report.selected;
      // Nothing left above the noise: no further effect could be told from it.
      if (!gap_significant(excess_rms(current, noise_))) break;
      const std::string label = best.candidate.label();
      remaining.erase(std::remove_if(remaining.begin(), remaining.end(),
                                     [&](const EffectCandidate& c) { return c.label() == label; }),
                      remaining.end());
    }

    report.calibrated_model = base.all;
    report.heldout_rms_after_rad = current;
    report.heldout_shrink_pct = shrink_pct(before, current);
    report.unexplained_pct =
        report.significant_gap ? 100.0 * std::min(1.0, excess_rms(current, noise_) / excess_before)
                               : 0.0;
    tell("stage analysis of the calibrated model", 0.99);
    report.calibrated = analyze_stages(base.all, runs_);
    return report;
  }

 private:
  static bool same_group(const EffectCandidate& a, const EffectCandidate& b) {
    return a.axis == b.axis;  // the same axis' actuator, or both payload / sensor
  }

  // The candidate's fit, then (when effects of its stage group were selected earlier) a joint
  // polish of theirs and its parameters from there: effects of one stage share its error, and an
  // effect fitted alone absorbs part of the next one's.
  void fit_group(const CraneModel& base, const detail::EffectFit& alone, CandidateScore& s) const {
    s.group = s.candidate;
    s.group_values = alone.values;
    if (selected_ == nullptr) return;
    EffectCandidate merged = s.candidate;
    merged.params.clear();
    for (const CandidateScore& earlier : *selected_) {
      if (!same_group(earlier.candidate, s.candidate)) continue;
      merged.params.insert(merged.params.end(), earlier.candidate.params.begin(),
                           earlier.candidate.params.end());
    }
    if (merged.params.empty()) return;
    merged.params.insert(merged.params.end(), s.candidate.params.begin(), s.candidate.params.end());
    CraneModel start = base;
    apply_effect(s.candidate, alone.values, start);
    const std::vector<double> x0 = effect_values(merged, start);
    const detail::EffectFit joint =
        detail::fit_effect(data_, base, merged, all_, &x0, options_.fit_evaluations);
    if (!(joint.loss < alone.loss)) return;
    s.group = merged;
    s.group_values = joint.values;
    s.values.assign(joint.values.end() - s.candidate.params.size(), joint.values.end());
  }

  // Copies the re-fitted values of the earlier effects of the best candidate's group into them.
  static void refresh_selected(const CandidateScore& best, std::vector<CandidateScore>& selected) {
    std::size_t offset = 0;
    for (CandidateScore& earlier : selected) {
      if (!same_group(earlier.candidate, best.candidate) ||
          best.group.params.size() == best.candidate.params.size()) {
        continue;
      }
      for (double& v : earlier.values) v = best.group_values[offset++];
    }
  }

  bool gap_significant(double excess_rad) const {
    return excess_rad > options_.min_gap_noise_factor * noise_ && excess_rad > options_.min_gap_rad;
  }

  // The first round's all-runs fit of a candidate: the warm start of its later-round fits.
  const std::vector<double>* first_round_fit(const EffectCandidate& c) const {
    if (warm_ == nullptr) return nullptr;
    const std::string label = c.label();
    for (const CandidateScore& s : *warm_) {
      if (s.candidate.label() == label) return &s.values;
    }
    return nullptr;
  }

  void tell(const std::string& step, double fraction) const {
    if (progress_ && !progress_(step, fraction)) throw DiagnosisCancelled{};
  }

  // Share of the current gap in the stage group a candidate is fitted on: its axis' actuator
  // cells, or every payload and sensor cell.
  static double group_share(const StageAnalysis& a, const EffectCandidate& c) {
    double share = 0.0;
    for (const GapCell& cell : a.cells) {
      const bool in_group = c.axis ? cell.stage == Stage::actuator && cell.channel == axis_channel(*c.axis)
                                   : cell.stage != Stage::actuator;
      if (in_group) share += cell.share;
    }
    return share;
  }

  // One round. Every candidate is fitted on all runs against its own stage and screened by the
  // share of the gap it removes there (its group's share of the gap times the part of the stage
  // error it explains): judging a candidate by its own stage keeps an effect elsewhere in the
  // chain from being absorbed by the wrong one. The best few are re-fitted per fold and ranked
  // by the share they remove on held-out runs; their full-chain held-out error is the figure the
  // report gives. Returns the scores best first (held-out scored ones first); fold_models
  // receives the per-fold models of the scored candidates, in the same order.
  std::vector<CandidateScore> score_round(const SelectionBase& base,
                                          const std::vector<EffectCandidate>& candidates,
                                          const std::vector<detail::SwingError>& base_errors,
                                          double before,
                                          std::vector<std::vector<CraneModel>>* fold_models) {
    const StageAnalysis analysis = analyze_stages(base.all, runs_);
    std::vector<CandidateScore> scores;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const EffectCandidate& c = candidates[i];
      tell("fitting " + c.label(), progress_fraction(0.5 * i / candidates.size()));
      scores.push_back(screen(base, analysis, c, before));
    }
    std::stable_sort(scores.begin(), scores.end(), [](const auto& a, const auto& b) {
      return a.insample_gap_removed_pct > b.insample_gap_removed_pct;
    });

    // Held-out scoring of the best screened candidates.
    const std::size_t scored =
        std::min<std::size_t>(scores.size(), std::max(1, options_.screened_per_round));
    std::vector<std::vector<double>> removed_per_run(scored, std::vector<double>(runs_.size(), 0.0));
    std::vector<std::vector<CraneModel>> models(scored);
    for (std::size_t j = 0; j < scored; ++j) {
      CandidateScore& s = scores[j];
      tell("held-out scoring of " + s.candidate.label(), progress_fraction(0.5 + 0.5 * j / scored));
      score_heldout(base, analysis, before, s, models[j], removed_per_run[j]);
    }
    set_confidence(base_errors, removed_per_run, scores);
    return best_first(std::move(scores), scored, std::move(models), fold_models);
  }

  // Screening of one candidate: its fit on all runs (warm-started from its first-round fit), the
  // share of the gap it removes in its own stage and its in-sample full-chain error.
  CandidateScore screen(const SelectionBase& base, const StageAnalysis& analysis,
                        const EffectCandidate& c, double before) const {
    const std::vector<double>* warm = first_round_fit(c);
    const detail::EffectFit fit = detail::fit_effect(
        data_, base.all, c, all_, warm,
        warm != nullptr ? options_.fold_evaluations : options_.fit_evaluations);
    CandidateScore s;
    s.candidate = c;
    s.values = fit.values;
    s.fit_status = fit.status;
    s.identified = detail::identified_params(data_, base.all, c, all_, fit);
    fit_group(base.all, fit, s);
    CraneModel m = base.all;
    apply_effect(s.group, s.group_values, m);
    const double stage_before = detail::stage_loss(data_, base.all, c, all_);
    s.insample_gap_removed_pct = removed_pct(group_share(analysis, c), stage_before,
                                             detail::stage_loss(data_, m, c, all_));
    std::vector<detail::SwingError> e;
    for (const MeasuredRun& r : runs_) e.push_back(detail::full_chain_error(m, r));
    s.insample_rms_rad = pooled_rms(e);
    s.heldout_rms_before_rad = before;
    return s;
  }

  // Held-out scoring of a screened candidate: its group re-fitted on each fold's training runs
  // (the fold models) and judged on the fold's test runs; removed_per_run receives the share of
  // the gap it removes on each held-out run.
  void score_heldout(const SelectionBase& base, const StageAnalysis& analysis, double before,
                     CandidateScore& s, std::vector<CraneModel>& models,
                     std::vector<double>& removed_per_run) const {
    const double share = group_share(analysis, s.candidate);
    models = base.fold;
    double stage_before = 0.0, stage_after = 0.0;
    for (std::size_t f = 0; f < folds_.size(); ++f) {
      const detail::EffectFit fit = detail::fit_effect(data_, base.fold[f], s.group,
                                                       folds_[f].train, &s.group_values,
                                                       options_.fold_evaluations);
      apply_effect(s.group, fit.values, models[f]);
      for (std::size_t i : folds_[f].test) {
        const double b = detail::stage_loss(data_, base.fold[f], s.candidate, {i});
        const double a = detail::stage_loss(data_, models[f], s.candidate, {i});
        stage_before += b;
        stage_after += a;
        removed_per_run[i] = removed_pct(share, b, a);
      }
    }
    s.heldout_gap_removed_pct = removed_pct(share, stage_before, stage_after);
    s.heldout_scored = true;
    s.heldout_rms_after_rad = pooled_rms(heldout_errors(runs_, folds_, models));
    s.shrink_pct = shrink_pct(before, s.heldout_rms_after_rad);
    const double excess_before = excess_rms(before, noise_);
    const double excess_shrink =
        shrink_pct(excess_before, excess_rms(s.heldout_rms_after_rad, noise_));
    s.significant = s.shrink_pct >= options_.min_shrink_pct &&
                    excess_shrink >= options_.min_excess_shrink_pct;
  }

  // Confidence: on how many held-out runs each scored candidate (the first removed_per_run.size()
  // scores) removes the largest share.
  void set_confidence(const std::vector<detail::SwingError>& base_errors,
                      const std::vector<std::vector<double>>& removed_per_run,
                      std::vector<CandidateScore>& scores) const {
    const std::size_t scored = removed_per_run.size();
    std::size_t n_test = 0;
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      if (base_errors[i].count == 0) continue;
      ++n_test;
      std::size_t winner = 0;
      for (std::size_t j = 1; j < scored; ++j) {
        if (removed_per_run[j][i] > removed_per_run[winner][i]) winner = j;
      }
      scores[winner].confidence += 1.0;
    }
    for (std::size_t j = 0; j < scored; ++j) scores[j].confidence /= std::max<std::size_t>(1, n_test);
  }

  // Best first: held-out scored (the first `scored`) by the share they remove held out, then the
  // rest in screening order; fold_models receives the scored ones' models in that order.
  static std::vector<CandidateScore> best_first(std::vector<CandidateScore> scores,
                                                std::size_t scored,
                                                std::vector<std::vector<CraneModel>> models,
                                                std::vector<std::vector<CraneModel>>* fold_models) {
    std::vector<std::size_t> order(scores.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (a < scored && b < scored) {
        return scores[a].heldout_gap_removed_pct > scores[b].heldout_gap_removed_pct;
      }
      return a < b;
    });
    std::vector<CandidateScore> sorted;
    fold_models->clear();
    for (std::size_t k : order) {
      sorted.push_back(std::move(scores[k]));
      if (k < scored) fold_models->push_back(std::move(models[k]));
    }
    return sorted;
  }

  double progress_fraction(double within_round) const {
    return (round_ + within_round) / std::max(1, rounds_) * 0.95;
  }

  const CraneModel& nominal_;
  const std::vector<MeasuredRun>& runs_;
  const DiagnosisOptions& options_;
  const DiagnosisProgress& progress_;
  DiagnosisData data_;
  std::vector<Fold> folds_;
  std::vector<std::size_t> all_;
  double noise_{0.0};
  int round_{0};
  int rounds_{1};
  const std::vector<CandidateScore>* warm_{nullptr};
  const std::vector<CandidateScore>* selected_{nullptr};  // effects kept so far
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
