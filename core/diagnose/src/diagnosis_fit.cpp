#include "diagnosis_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "swingfree/sim/nlopt_local.hpp"

namespace swingfree::detail {

namespace {

// The scan of a limit parameter over its box: a coarse pass of kLimitCoarseSteps intervals, then
// the fine grid of kLimitScanSteps intervals one coarse interval either side of the coarse best
// (the loss is flat beyond the value the runs reach and its minimum sits at the kink next to it).
constexpr int kLimitScanSteps = 40;
constexpr int kLimitCoarseSteps = 10;

std::vector<double> to_values(const EffectCandidate& c, const double* x) {
  std::vector<double> v(c.params.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i] = c.params[i].lo + x[i] * (c.params[i].hi - c.params[i].lo);
  }
  return v;
}

// Parameter i's value in the unit box, clamped to it.
double to_box(const EffectCandidate& c, std::size_t i, double value) {
  const double span = c.params[i].hi - c.params[i].lo;
  return span > 0.0 ? std::clamp((value - c.params[i].lo) / span, 0.0, 1.0) : 0.0;
}

std::vector<double> to_box(const EffectCandidate& c, const std::vector<double>& values) {
  std::vector<double> x(values.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = to_box(c, i, values[i]);
  return x;
}

// Deterministic starts: six levels for one parameter, four per parameter for more (limits get a
// finer scan after the grid). The lower end is a level: there a delay, a lag or a dead-zone is
// absent, and a parameter the runs show none of belongs there.
std::vector<std::vector<double>> start_grid(std::size_t n) {
  std::vector<std::vector<double>> out;
  const std::vector<double> levels = n == 1 ? std::vector<double>{0.0, 0.05, 0.275, 0.5, 0.725, 0.95}
                                            : std::vector<double>{0.0, 0.2, 0.5, 0.8};
  std::vector<std::size_t> idx(n, 0);
  while (true) {
    std::vector<double> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = levels[idx[i]];
    out.push_back(p);
    std::size_t i = 0;
    while (i < n && ++idx[i] == levels.size()) idx[i++] = 0;
    if (i == n) break;
  }
  return out;
}

bool inside(const EffectCandidate& c, const std::vector<double>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!(values[i] >= c.params[i].lo && values[i] <= c.params[i].hi)) return false;
  }
  return true;
}

}  // namespace

DiagnosisData make_diagnosis_data(const std::vector<MeasuredRun>& runs) {
  DiagnosisData d;
  d.runs = &runs;
  d.motion.reserve(runs.size());
  for (const MeasuredRun& r : runs) {
    d.motion.push_back(smoothed_motion(r));
    d.joint_floor.push_back(joint_floor_rms_si(r));
  }
  return d;
}

namespace {

// A model's stage error on run i (see stage_loss). sse HUGE_VAL when the model diverges.
RunLoss run_stage_loss(const DiagnosisData& data, const CraneModel& model, const EffectCandidate& c,
                       std::size_t i) {
  const MeasuredRun& run = (*data.runs)[i];
  RunLoss out;
  if (c.axis) {
    const int a = static_cast<int>(*c.axis);
    const RunSignals s = simulate_signals(model, run);
    if (!s.completed) return {HUGE_VAL, run.size()};
    const SmoothedSignal rate = smooth_joint(s.joint[a], run.sample_hz);
    for (std::size_t k = 0; k < run.size(); ++k) {
      const double d = rate.rate[k] - data.motion[i].rate[a][k];
      out.sse += d * d;
    }
    out.count = run.size();
  } else {
    const RunSignals s = replay_signals(model, data.motion[i].path);
    if (!s.completed) return {HUGE_VAL, 2 * run.size()};
    for (std::size_t k = 0; k < run.size(); ++k) {
      const double d1 = s.swing_tangential_rad[k] - run.swing_tangential_rad[k];
      const double d2 = s.swing_radial_rad[k] - run.swing_radial_rad[k];
      out.sse += d1 * d1 + d2 * d2;
    }
    out.count = 2 * run.size();
  }
  return out;
}

double mean_loss(double sse, std::size_t n) { return n == 0 ? 0.0 : sse / n; }

}  // namespace

double stage_loss(const DiagnosisData& data, const CraneModel& model, const EffectCandidate& c,
                  const std::vector<std::size_t>& use) {
  double sse = 0.0;
  std::size_t n = 0;
  for (std::size_t i : use) {
    const RunLoss l = run_stage_loss(data, model, c, i);
    if (!std::isfinite(l.sse)) return HUGE_VAL;
    sse += l.sse;
    n += l.count;
  }
  return mean_loss(sse, n);
}

std::string effect_key(const EffectCandidate& c, const std::vector<double>& values) {
  std::string key = c.label();
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &values[i], sizeof bits);
    key += " " + c.params[i].name + "=" + std::to_string(bits);
  }
  return key;
}

EffectFit fit_effect(const DiagnosisData& data, const CraneModel& base, const std::string& base_key,
                     const EffectCandidate& c, const std::vector<std::size_t>& use,
                     const std::vector<double>* warm_start, int evaluations) {
  CraneModel trial = base;
  auto cost = [&](const double* x) {
    const std::vector<double> v = to_values(c, x);
    apply_effect(c, v, trial);
    const double f = stage_loss(data, trial, c, use);
    return std::isfinite(f) ? f : HUGE_VAL;
  };
  // The start grid's cost, each run's part simulated once for every track on this base model.
  auto grid_cost = [&](const double* x) {
    const std::vector<double> v = to_values(c, x);
    const std::string key = base_key + " | " + effect_key(c, v) + " | run ";
    bool applied = false;
    double sse = 0.0;
    std::size_t n = 0;
    for (std::size_t i : use) {
      auto [it, fresh] = data.grid_losses.try_emplace(key + std::to_string(i));
      if (fresh) {
        if (!applied) apply_effect(c, v, trial);
        applied = true;
        it->second = run_stage_loss(data, trial, c, i);
      }
      if (!std::isfinite(it->second.sse)) return HUGE_VAL;
      sse += it->second.sse;
      n += it->second.count;
    }
    return mean_loss(sse, n);
  };

  // Starting point of the local polish: the warm start, or the best point of the grid.
  std::vector<double> x0;
  double step = 0.05;
  if (warm_start != nullptr) {
    x0 = to_box(c, *warm_start);
  } else {
    // Grid starts, plus the base model's own values (a re-fitted servo parameter's nominal).
    std::vector<std::vector<double>> starts = start_grid(c.params.size());
    const std::vector<double> own = effect_values(c, base);
    if (inside(c, own)) starts.push_back(to_box(c, own));
    double best_cost = HUGE_VAL;
    for (const auto& p : starts) {
      const double f = grid_cost(p.data());
      if (f < best_cost) {
        best_cost = f;
        x0 = p;
      }
    }
    // Limits: a scan of each from the best grid point finds the kink next to the flat; the
    // value that just reaches the runs' fastest speed is a coarse point too.
    for (std::size_t i = 0; i < c.params.size(); ++i) {
      if (!c.params[i].limit) continue;
      std::vector<double> x = x0;
      auto try_box = [&](double xi) {
        x[i] = xi;
        const double f = grid_cost(x.data());
        if (f < best_cost) {
          best_cost = f;
          x0 = x;
        }
      };
      auto try_at = [&](int k) { try_box(static_cast<double>(k) / kLimitScanSteps); };
      constexpr int stride = kLimitScanSteps / kLimitCoarseSteps;
      for (int k = 0; k <= kLimitScanSteps; k += stride) try_at(k);
      if (c.params[i].reached) try_box(to_box(c, i, *c.params[i].reached));
      const int centre = static_cast<int>(std::lround(x0[i] * kLimitScanSteps));
      for (int k = std::max(0, centre - stride + 1); k <= std::min(kLimitScanSteps, centre + stride - 1); ++k) {
        if (k % stride != 0) try_at(k);
      }
    }
    step = 0.1;
  }

  EffectFit fit;
  if (evaluations <= 0) {
    // No polish: the best start (or the warm start itself).
    fit.values = to_values(c, x0.data());
    fit.loss = grid_cost(x0.data());
    fit.status = "START_GRID";
    return fit;
  }
  LocalSearch search;
  search.algorithm = NLOPT_LN_BOBYQA;
  search.max_evaluations = evaluations;
  search.initial_step = step;
  search.xtol_rel = 1e-4;
  search.ftol_rel = 1e-6;
  const LocalOutcome outcome = minimize_in_unit_box(search, x0, cost, [] { return false; });
  fit.values = to_values(c, outcome.x.data());
  fit.loss = outcome.cost;
  fit.status = nlopt_status_text(outcome.status);
  // BOBYQA moves a start closer than its initial step to a bound onto the bound or a step away
  // and never evaluates the start itself: a limit's kink a few per cent from its range's end is
  // such a start. The polish keeps the start where it found nothing better.
  const double start_loss = grid_cost(x0.data());
  if (start_loss <= fit.loss) {
    fit.values = to_values(c, x0.data());
    fit.loss = start_loss;
  }
  return fit;
}

std::vector<bool> identified_params(const DiagnosisData& data, const CraneModel& base,
                                    const EffectCandidate& c, const std::vector<std::size_t>& use,
                                    const EffectFit& fit) {
  constexpr double kProbe = 0.05;        // of the parameter's range
  constexpr double kMinIncrease = 0.01;  // of the fit's loss
  std::vector<bool> out(c.params.size(), true);
  CraneModel trial = base;
  for (std::size_t i = 0; i < c.params.size(); ++i) {
    const double span = c.params[i].hi - c.params[i].lo;
    bool flat = true;
    for (double dir : {-1.0, 1.0}) {
      std::vector<double> v = fit.values;
      v[i] = std::clamp(v[i] + dir * kProbe * span, c.params[i].lo, c.params[i].hi);
      if (v[i] == fit.values[i]) continue;
      apply_effect(c, v, trial);
      flat = flat && stage_loss(data, trial, c, use) - fit.loss < kMinIncrease * fit.loss;
    }
    out[i] = !flat;
  }
  return out;
}

ChainError full_chain_error(const DiagnosisData& data, const CraneModel& model, std::size_t run) {
  const MeasuredRun& r = (*data.runs)[run];
  const std::array<double, kAxisCount>& floor = data.joint_floor[run];
  ChainError e;
  e.swing.count = 2 * r.size();
  for (double f : floor) e.joint_floors.count += f > 0.0 ? r.size() : 0;
  const RunSignals s = simulate_signals(model, r);
  if (!s.completed) {
    e.swing.sse = HUGE_VAL;
    e.joint_floors.sse = HUGE_VAL;
    return e;
  }
  for (std::size_t k = 0; k < r.size(); ++k) {
    const double d1 = s.swing_tangential_rad[k] - r.swing_tangential_rad[k];
    const double d2 = s.swing_radial_rad[k] - r.swing_radial_rad[k];
    e.swing.sse += d1 * d1 + d2 * d2;
    for (int a = 0; a < kAxisCount; ++a) {
      const double d = floor[a] > 0.0 ? (s.joint[a][k] - r.joint[a][k]) / floor[a] : 0.0;
      e.joint_floors.sse += d * d;
    }
  }
  return e;
}

}  // namespace swingfree::detail
