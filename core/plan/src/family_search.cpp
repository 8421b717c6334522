#include "family_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Dense>  // IWYU pragma: keep

#include "slow_mode_hold.hpp"
#include "swingfree/plan/metrics.hpp"
#include "swingfree/plan/plan_encoding.hpp"
#include "swingfree/plan/plan_evaluation.hpp"
#include "swingfree/sim/forkable_run.hpp"
#include "swingfree/sim/payload.hpp"

namespace swingfree::detail {

namespace {

// Coast speeds tried, as fractions of the speed limit (or of a short move's own speed), fastest
// first; the first that meets the tolerances wins. The limit itself first (after
// kSaturatedCoast where that applies): the tests' independent engine flies such coasts within
// 0.2 % of the peak of the core; below it the servo keeps voltage headroom for its integral
// path; slower: the joints' position loops leave less creep after tf.
constexpr double kSpeedFractions[] = {1.0, 0.97, 0.93, 0.88, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3};
// Under saturation allowed a servo's coasts are tried beyond the limit first: the amplifier then
// saturates through the coast and the joint runs at its saturated speed at once, where at the
// limit it falls short of it until the integral path has wound up (on the slew's 0.088 1/s slow
// mode: the first seconds of a coast run at about 97 %). The drain spikes take the extra windup.
constexpr double kSaturatedCoast = 1.03;
// When another family follows, slower coasts stop being tried after kStalledCoasts of them in a
// row left the worst constraint ratio above kProgress of the best so far: the tolerance they
// miss does not yield to speed (a small move's residual against the dead-zone, for one).
constexpr double kProgress = 0.9;
constexpr int kStalledCoasts = 2;
// The solve stops once every constraint ratio is at most this: margin for a crane that is not
// exactly the model.
constexpr double kTargetRatio = 0.4;
constexpr int kMaxIterations = 14;
// Beyond kMaxIterations an unpinned solve goes on, up to kMaxConvergingIterations, while its
// last kConvergingSpan iterations at least scaled the squared residual norm by kConvergingShare.
constexpr int kMaxConvergingIterations = 24;
constexpr int kConvergingSpan = 4;
constexpr double kConvergingShare = 0.5;
// A shortening step starts next to a feasible plan: it ends sooner, failing as a shorter step.
constexpr int kMaxPinnedIterations = 6;
// A coast's solves that end beyond the tolerances by at most this worst ratio get one more, from
// where they ended with the hold grown by kNearMissHold longest periods.
constexpr double kNearMiss = 2.0;
constexpr double kNearMissHold = 0.25;
// Forward-difference step, in unknown scales.
constexpr double kDifferenceStep = 0.01;
// The shortening continuation: first step (in longest periods), resolution, the margin a
// shortened plan must keep, and the weight of the row that pins its duration (per the pin's
// resolution of difference).
constexpr double kFirstShorteningStep = 0.2;
constexpr double kDurationResolution_s = 0.05;
constexpr double kShortenedRatio = 0.7;
constexpr double kPinWeight = 3.0;
// A shortened plan this close beyond the families' target tries the target itself (shorten()).
constexpr double kAimAtTarget_s = 2.0 * kDurationResolution_s;
// How much longer a plan may become for margin (keep_margin()).
constexpr double kMarginDurationShare = 0.02;
// Residual window, in end periods, that the solve's trials fly (the swing samples need two; the
// rest shows the joints' creep): the point a solve ends at is flown on the full window.
constexpr double kScreenPeriods = 2.5;

// Residual swing is sampled at this many points per period over kSampledPeriods after tf.
constexpr int kSamplesPerPeriod = 8;
constexpr int kSampledPeriods = 2;
constexpr int kSwingSamples = kSamplesPerPeriod * kSampledPeriods;
constexpr double kFirstSample_s = 0.02;

// A run's view of what the solve drives to zero: the swing (from rest) at kSwingSamples points
// after tf, and the joints at the start of the hold window and at the window end.
struct Flight {
  ManeuverMetrics metrics;
  std::array<double, 2 * kSwingSamples> swing{};  // tangential, radial per point (rad)
  std::array<double, kAxisCount> joint_at_hold{};
  std::array<double, kAxisCount> joint_at_end{};
};

// Streams a run into its metrics and the swing samples (linear between run samples).
class FlightSink final : public SampleSink {
 public:
  FlightSink(const CraneModel& model, const JointCommands& commands,
             const StartConfiguration& start, const MetricsSpec& spec, double end_period_s)
      : model_(model), metrics_(model, commands, start, spec), spec_(spec),
        step_s_(end_period_s / kSamplesPerPeriod) {}
  bool on_sample(const Sample& s) override {
    const bool more = metrics_.on_sample(s);
    const SwingState rest = rest_swing(model_.geometry, model_.effects, s.joint[0]);
    const double e1 = s.swing_tangential_rad - rest.tangential_rad;
    const double e2 = s.swing_radial_rad - rest.radial_rad;
    while (next_ < kSwingSamples && have_prev_ && sample_time(next_) <= s.t_s) {
      const double t = sample_time(next_);
      const double f = s.t_s > prev_t_ ? (t - prev_t_) / (s.t_s - prev_t_) : 1.0;
      flight_.swing[2 * next_] = prev_e1_ + f * (e1 - prev_e1_);
      flight_.swing[2 * next_ + 1] = prev_e2_ + f * (e2 - prev_e2_);
      ++next_;
    }
    have_prev_ = true;
    prev_t_ = s.t_s;
    prev_e1_ = e1;
    prev_e2_ = e2;
    if (!have_hold_ && s.t_s >= spec_.hold_from_s) {
      have_hold_ = true;
      for (int a = 0; a < kAxisCount; ++a) flight_.joint_at_hold[a] = s.joint[a];
    }
    for (int a = 0; a < kAxisCount; ++a) flight_.joint_at_end[a] = s.joint[a];
    return more;
  }
  Flight result() {
    flight_.metrics = metrics_.result();
    return flight_;
  }
  // A copy goes on with another plan on the same cable (MetricsSink::continue_under).
  void continue_under(const JointCommands& commands, const MetricsSpec& spec) {
    metrics_.continue_under(commands, spec);
    spec_ = spec;
  }

 private:
  // The first point just after tf: the servos' creep right after the command's end leaves its
  // largest swing there.
  double sample_time(int k) const { return spec_.command_end_s + kFirstSample_s + k * step_s_; }

  const CraneModel& model_;
  MetricsSink metrics_;
  MetricsSpec spec_;
  double step_s_;
  int next_{0};
  bool have_prev_{false};
  double prev_t_{0.0}, prev_e1_{0.0}, prev_e2_{0.0};
  bool have_hold_{false};
  Flight flight_{};
};

// A flight with copies of its run and sink every kCheckpointSamples samples, up to its tf: a
// finite-difference trial continues the copy taken at or before its first change (ForkableRun).
constexpr std::size_t kCheckpointSamples = 20;

struct FlightCheckpoint {
  ForkableRun run;
  FlightSink sink;  // refers to commands of a finished flight: continue_under() before use
};

struct FlightRecord {
  JointCommands commands;
  double command_end_s{0.0};
  std::vector<FlightCheckpoint> checkpoints;  // at samples 0, kCheckpointSamples, ...
};

// The plan started at once: where every active axis' command (rate histories only, each moving)
// is still zero for whole command samples after t = 0, all of them shifted earlier by those
// samples. The crane rests in equilibrium until its first command, so the shifted plan flies the
// same maneuver, sooner; a solve can leave its first pulse late (nothing pulls it to t = 0).
ManeuverPlan started_at_once(const ManeuverPlan& plan, double sample_s) {
  double idle_s = std::numeric_limits<double>::infinity();
  for (const AxisManeuver& axis : plan.axis) {
    if (!axis.active) continue;
    if (axis.basis != Basis::piecewise_linear) return plan;
    const std::vector<double>& v = axis.knots.knot_rates();
    const auto moving = std::find_if(v.begin(), v.end(), [](double rate) { return rate != 0.0; });
    if (moving == v.end()) return plan;
    const std::size_t k = static_cast<std::size_t>(moving - v.begin());
    idle_s = std::min(idle_s, k == 0 ? 0.0 : axis.knots.knot_times_s()[k - 1]);
  }
  const double shift_s = std::floor(idle_s / sample_s + 1e-9) * sample_s;
  if (!(shift_s > 0.0) || !std::isfinite(shift_s)) return plan;  // no active axis: infinite
  ManeuverPlan out = plan;
  for (AxisManeuver& axis : out.axis) {
    if (!axis.active) continue;
    std::vector<double> t, v;
    const std::vector<double>& t0 = axis.knots.knot_times_s();
    const std::vector<double>& v0 = axis.knots.knot_rates();
    for (std::size_t k = 0; k < t0.size(); ++k) {
      if (t0[k] < shift_s) continue;
      if (t.empty() && t0[k] > shift_s) t.push_back(0.0), v.push_back(0.0);
      t.push_back(t0[k] - shift_s);
      v.push_back(v0[k]);
    }
    axis.knots = RateProfile(t, v);
  }
  return out;
}

class FamilySolve {
 public:
  FamilySolve(const ManeuverRequest& r, const SolveFamily& family, bool exhaustive,
              SlowMode slow_mode, double joint_row_weight, double good_enough_s,
              const std::function<bool()>& count_evaluation)
      : r_(r), family_(family), exhaustive_(exhaustive),
        slow_mode_(r.model.actuators.model == ActuatorModel::servo ? slow_mode
                                                                   : SlowMode::ignore),
        joint_row_weight_(joint_row_weight),
        good_enough_s_(good_enough_s),
        count_(count_evaluation),
        cables_(design_cable_lengths(r)), axes_(axis_setups(r)) {}

  // Tries the coast speeds fastest first; the first plan that meets the tolerances is shortened
  // and wins. The search does not look at max_duration (optimize() checks the result against
  // it), so a larger bound can never give a longer plan.
  FamilySearchOutcome run() {
    FamilySearchOutcome out;
    double best_ratio = kInfeasible;
    // Slower coasts are tried while the plans stay within the request's own time horizon (the
    // one without max_duration, so that the bound cannot change the search).
    const double horizon_s = own_time_horizon_s(r_);
    int stalled = 0;  // slower coasts in a row that brought no progress
    const std::vector<Coast> coasts = coasts_to_try(horizon_s);
    for (std::size_t i = 0; i < coasts.size(); ++i) {
      const double fraction = coasts[i].fraction;
      std::vector<double> x = family_.seed(fraction);
      x[family_.hold_index(x)] += coasts[i].hold_s;
      double ratio = kInfeasible;
      swing_allowance_rad_.assign(cables_.size(), 0.0);
      pin_.reset();
      Eigen::MatrixXd jacobian;
      if (!solve(x, fraction, kTargetRatio, &ratio, &jacobian) ||
          !solve_other_seeds(fraction, &x, &ratio, &jacobian) ||
          !solve_again_if_near(fraction, &x, &ratio, &jacobian)) {
        out.stop_reason = "cancelled or evaluation budget reached";
        break;
      }
      const ManeuverPlan plan = family_.plan_at(x, fraction);
      // Slower coasts are worth trying while they bring the plans closer to the tolerances.
      stalled = ratio < kProgress * best_ratio ? 0 : stalled + 1;
      if (!out.feasible && (out.plan.duration_s() == 0.0 || ratio < best_ratio)) {
        best_ratio = ratio;
        out.worst_ratio = ratio;
        out.plan = plan;
      }
      if (ratio <= 1.0) {
        const double before_s = plan.duration_s();
        if (!shorten(x, fraction, &ratio, &jacobian) || !keep_margin(x, fraction, &ratio)) {
          out.stop_reason = "cancelled or evaluation budget reached";
          break;
        }
        const ManeuverPlan shortened =
            started_at_once(family_.plan_at(x, fraction), 1.0 / r_.sample_hz);
        if (!out.feasible || shortened.duration_s() < out.plan.duration_s()) {
          out.feasible = true;
          out.worst_ratio = ratio;
          out.plan = shortened;
          char buf[200];
          std::snprintf(buf, sizeof buf,
                        "%s at %.0f %% of the speed limit, shortened from %.3f s; worst "
                        "tolerance ratio %.2f",
                        family_.name(), 100.0 * fraction, before_s, ratio);
          out.stop_reason = buf;
        }
        // A slower coast is worth a solve only where this plan ended a longest period beyond
        // that coast's seed: the solve grew the hold to meet the joints' tolerances.
        if (i + 1 == coasts.size() ||
            out.plan.duration_s() <= seed_duration_s(coasts[i + 1]) + longest_period_s(r_)) {
          return out;
        }
        continue;
      }
      if (plan.duration_s() > horizon_s) break;  // later coasts only take longer
      if (!exhaustive_ && stalled >= kStalledCoasts) break;
    }
    if (out.stop_reason.empty()) {
      out.stop_reason = std::string("no plan of ") + family_.name() + " met the tolerances";
    }
    return out;
  }

 private:
  static constexpr double kInfeasible = 1e9;

  // A coast speed and the hold its seed gets.
  struct Coast {
    double fraction{1.0};
    double hold_s{0.0};
  };

  // A coast's seed's duration, its hold included.
  double seed_duration_s(const Coast& c) const {
    std::vector<double> x = family_.seed(c.fraction);
    x[family_.hold_index(x)] += c.hold_s;
    return family_.plan_at(x, c.fraction).duration_s();
  }

  // The coasts in the order they are tried: the speeds fastest first (a servo's saturated coast
  // first under saturation allowed), without holds, unless the slow mode is heeded (SlowMode):
  // then a coast whose joints would creep beyond kHopelessCreep is left out unless it gets a
  // hold (slow_mode_hold()), the seeds' durations, hold included, set the order (a faster coast
  // leaves more error to drain; ties fastest first), and the slowest coast stays where every one
  // is left out (the search returns a plan, feasible or not).
  std::vector<Coast> coasts_to_try(double horizon_s) {
    std::vector<Coast> out;
    if (slow_mode_ == SlowMode::ignore) {
      if (r_.saturation == Saturation::allowed &&
          r_.model.actuators.model == ActuatorModel::servo) {
        out.push_back({kSaturatedCoast, 0.0});
      }
      for (double fraction : kSpeedFractions) out.push_back({fraction, 0.0});
      return out;
    }
    const double tolerance = r_.position_tolerance_rad;
    std::vector<std::pair<double, Coast>> by_duration;
    for (double fraction : kSpeedFractions) {
      const std::vector<double> x = family_.seed(fraction);
      const ManeuverPlan seed_plan = family_.plan_at(x, fraction);
      // `skip` needs only the creep without a hold: no hold grows beyond the seed's end.
      const SlowModeHold h = slow_mode_hold(
          r_, seed_plan, slow_mode_ == SlowMode::wait ? horizon_s : seed_plan.duration_s());
      if (h.creep_rad <= kHopelessCreep * tolerance) {
        by_duration.push_back({seed_plan.duration_s(), {fraction, 0.0}});
      }
      if (slow_mode_ == SlowMode::wait && h.creep_rad > kHeldCreep * tolerance && h.hold_s) {
        by_duration.push_back({seed_plan.duration_s() + *h.hold_s, {fraction, *h.hold_s}});
      }
    }
    std::stable_sort(by_duration.begin(), by_duration.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& entry : by_duration) out.push_back(entry.second);
    if (out.empty()) out.push_back({kSpeedFractions[std::size(kSpeedFractions) - 1], 0.0});
    return out;
  }

  // Flies a plan on one design cable; records its checkpoints into `record`, or continues from
  // those of `base` where the plan first differs from base's.
  Flight fly(const ManeuverPlan& plan, double cable_m, const FlightRecord* base,
             FlightRecord* record) const {
    StartConfiguration start = r_.start, end = r_.end;
    start.cable_m = cable_m;
    end.cable_m = r_.end.cable_m + (cable_m - r_.start.cable_m);
    MetricsSpec spec = make_metrics_spec(r_.model, plan.duration_s(), end,
                                         r_.residual_tolerance_pct, r_.position_tolerance_rad,
                                         r_.cable_tolerance_m, window_periods_);
    spec.hold_from_s = spec.command_end_s + pendulum_period_s(r_.model.geometry,
                                                              std::max(start.cable_m, end.cable_m));
    const JointCommands commands = plan.commands();
    const double end_period_s = pendulum_period_s(r_.model.geometry, end.cable_m);
    SimulationOptions options;
    options.sample_hz = r_.sample_hz;
    options.duration_s = spec.window_end_s + 1.0 / r_.sample_hz;
    if (!ForkableRun::supports(r_.model) || (base == nullptr && record == nullptr)) {
      FlightSink sink(r_.model, commands, start, spec, end_period_s);
      simulate(r_.model, commands, start, options, sink);
      return sink.result();
    }
    // simulate()'s samples, in chunks.
    const std::size_t last = last_sample_index(options);
    std::optional<ForkableRun> run;
    std::optional<FlightSink> sink;
    if (base != nullptr && !base->checkpoints.empty()) {
      const double fork_s = std::min({first_difference_s(base->commands, commands),
                                      base->command_end_s, spec.command_end_s});
      const std::size_t k = static_cast<std::size_t>(std::floor(fork_s * options.sample_hz));
      const FlightCheckpoint& c =
          base->checkpoints[std::min(k / kCheckpointSamples, base->checkpoints.size() - 1)];
      run.emplace(c.run);
      sink.emplace(c.sink);
      sink->continue_under(commands, spec);
    } else {
      run.emplace(r_.model, start, options.sample_hz, options.max_step_s);
      sink.emplace(r_.model, commands, start, spec, end_period_s);
    }
    if (record != nullptr) {
      record->commands = commands;
      record->command_end_s = spec.command_end_s;
      record->checkpoints.clear();
    }
    for (std::size_t k = run->sample_index(); k < last;) {
      std::size_t next = last;
      if (record != nullptr && static_cast<double>(k) / options.sample_hz <= spec.command_end_s) {
        record->checkpoints.push_back({*run, *sink});
        next = std::min(last, k + kCheckpointSamples);
      }
      if (run->run_to(commands, next, next == last, *sink) != SimulationStatus::completed) break;
      k = next;
    }
    return sink->result();
  }

  // The family's other starts at this coast speed, each solved beside the first one's solve
  // (x, ratio) until a feasible plan is good enough: the best is kept (the shortest of feasible
  // plans, else the one closest to the tolerances), decodable (its layout seeded again when a
  // later start did not win). False when cancelled or out of budget.
  bool solve_other_seeds(double fraction, std::vector<double>* x, double* ratio,
                         Eigen::MatrixXd* jacobian) {
    int kept = -1;  // the seed
    std::vector<double> kept_allowance_rad = swing_allowance_rad_;
    for (int k = 0;; ++k) {
      const double kept_s = family_.plan_at(*x, fraction).duration_s();
      if (*ratio <= 1.0 && kept_s <= good_enough_s_) break;
      std::optional<std::vector<double>> other = family_.other_seed(fraction, k);
      if (!other) break;
      double other_ratio = kInfeasible;
      Eigen::MatrixXd other_jacobian;
      swing_allowance_rad_.assign(cables_.size(), 0.0);
      if (!solve(*other, fraction, kTargetRatio, &other_ratio, &other_jacobian)) return false;
      const bool better = other_ratio <= 1.0 && *ratio <= 1.0
                              ? family_.plan_at(*other, fraction).duration_s() < kept_s
                              : other_ratio < *ratio;
      if (better) {
        *x = std::move(*other);
        *ratio = other_ratio;
        *jacobian = std::move(other_jacobian);
        kept = k;
        kept_allowance_rad = swing_allowance_rad_;
      }
      // plan_at() decodes in the layout seeded last: the kept one's for the next comparison.
      if (kept < 0) {
        family_.seed(fraction);
      } else if (kept != k) {
        family_.other_seed(fraction, kept);
      }
    }
    swing_allowance_rad_ = kept_allowance_rad;
    return true;
  }

  // A coast whose solves ended beyond the tolerances by at most kNearMiss is solved once more
  // from there with a fresh Jacobian (the one carried along led the solve where it could not
  // leave) and a longer hold: a near miss is often the joints' creep after tf dragging the
  // payload (the luff's position mode), which the solve does not wait for against the hold's
  // pull. Kept where it ends closer. False when cancelled or out of budget.
  bool solve_again_if_near(double fraction, std::vector<double>* x, double* ratio,
                           Eigen::MatrixXd* jacobian) {
    if (*ratio <= 1.0 || *ratio > kNearMiss) return true;
    std::vector<double> again = *x;
    again[family_.hold_index(again)] += kNearMissHold * longest_period_s(r_);
    double again_ratio = kInfeasible;
    Eigen::MatrixXd again_jacobian;
    if (!solve(again, fraction, kTargetRatio, &again_ratio, &again_jacobian)) return false;
    if (again_ratio < *ratio) {
      *x = std::move(again);
      *ratio = again_ratio;
      *jacobian = std::move(again_jacobian);
    }
    return true;
  }

  // Residuals in tolerance units over the design cable lengths (the swing samples after tf over
  // the allowed residual amplitude, the joints' mid-hold error and creep over their tolerance
  // times joint_row_weight_, and the pull towards the shorter plan) and the worst constraint
  // ratio of the real metrics. False when the evaluation was refused. Records the flights'
  // checkpoints (one per design cable) into `record`, or continues those of `base` (fly()).
  bool evaluate(const std::vector<double>& x, double fraction, Eigen::VectorXd* residuals,
                double* worst_ratio, std::vector<FlightRecord>* record = nullptr,
                const std::vector<FlightRecord>* base = nullptr) {
    const ManeuverPlan plan = family_.plan_at(x, fraction);
    if (record != nullptr) record->resize(cables_.size());
    const int per_cable = 2 * kSwingSamples + 2 * kAxisCount;
    const std::vector<double> pulls = family_.pulls(x);
    const int tail = 1 + static_cast<int>(pulls.size());
    residuals->resize(per_cable * static_cast<int>(cables_.size()) + tail);
    // The continuation's pinned duration (shorten()), on the family's continuous duration; zero
    // while none is pinned.
    (*residuals)(residuals->size() - tail) =
        pin_ ? kPinWeight * (family_.pinned_duration_s(x, fraction) - pin_->duration_s) /
                   pin_->resolution_s
             : 0.0;
    // The family's weak pulls: among plans that meet the tolerances, the solve prefers the
    // shorter.
    for (std::size_t k = 0; k < pulls.size(); ++k) {
      (*residuals)(residuals->size() - tail + 1 + static_cast<int>(k)) = pulls[k];
    }
    *worst_ratio = 0.0;
    for (std::size_t c = 0; c < cables_.size(); ++c) {
      if (!count_()) return false;
      const Flight f = fly(plan, cables_[c], base != nullptr ? &(*base)[c] : nullptr,
                           record != nullptr ? &(*record)[c] : nullptr);
      if (!f.metrics.completed) {
        residuals->setConstant(kInfeasible);
        *worst_ratio = kInfeasible;
        return true;
      }
      if (swing_allowance_rad_[c] == 0.0) {
        swing_allowance_rad_[c] =
            r_.residual_tolerance_pct / 100.0 *
            std::max({f.metrics.peak_swing_tangential_rad, f.metrics.peak_swing_radial_rad,
                      kResidualReferenceFloor_rad});
      }
      const int base = per_cable * static_cast<int>(c);
      for (int k = 0; k < 2 * kSwingSamples; ++k) {
        (*residuals)(base + k) = f.swing[k] / swing_allowance_rad_[c];
      }
      const double target_shift = cables_[c] - r_.start.cable_m;
      // Every joint must hold on its target, also one the request leaves where it is (a slew
      // alone may raise the luff and lower it again); one that never moves adds zero rows.
      for (int i = 0; i < kAxisCount; ++i) {
        const double target = joint_value(r_.end, static_cast<Axis>(i)) +
                              (i == static_cast<int>(Axis::hoist) ? target_shift : 0.0);
        // The joint must hold: centred on its target, and not creeping across the window (the
        // servos' position loops move a joint left behind its command long after tf). A
        // screening window's creep is extrapolated linearly to the full window: exact for the
        // slew's slow mode, an overestimate for the faster luff and hoist.
        const double creep_to_end =
            (f.joint_at_end[i] - f.joint_at_hold[i]) * creep_extrapolation(cables_[c]);
        const double mid = f.joint_at_hold[i] + 0.5 * creep_to_end - target;
        const double creep = 0.5 * creep_to_end;
        // At weight 1 exactly error / tolerance: the solve's path follows the rows' last bits.
        (*residuals)(base + 2 * kSwingSamples + 2 * i) =
            joint_row_weight_ * (mid / axes_[i].tolerance);
        (*residuals)(base + 2 * kSwingSamples + 2 * i + 1) =
            joint_row_weight_ * (creep / axes_[i].tolerance);
      }
      *worst_ratio = std::max(*worst_ratio, constraint_ratio(f.metrics));
    }
    return true;
  }

  // Full-window creep over the flown window's, from the hold start (one longest period after
  // tf) to each window's end (end periods after tf).
  double creep_extrapolation(double cable_m) const {
    const double end_cable = r_.end.cable_m + (cable_m - r_.start.cable_m);
    const double end_period = pendulum_period_s(r_.model.geometry, end_cable);
    const double hold = pendulum_period_s(r_.model.geometry, std::max(cable_m, end_cable));
    const double flown = window_periods_ * end_period - hold;
    const double full = kResidualWindowPeriods * end_period - hold;
    return flown > 0.0 ? full / flown : 1.0;
  }

  double constraint_ratio(const ManeuverMetrics& m) const {
    double q = m.residual_of_peak_pct / r_.residual_tolerance_pct;
    const double tol[kAxisCount] = {r_.position_tolerance_rad, r_.position_tolerance_rad,
                                    r_.cable_tolerance_m};
    for (int a = 0; a < kAxisCount; ++a) {
      q = std::max(q, std::max(m.held_joint_error[a], std::abs(m.final_joint_error[a])) / tol[a]);
    }
    return std::isfinite(q) ? q : kInfeasible;
  }

  // Forward-difference Jacobian in scaled unknowns; each trial continues x's flights (`flown`)
  // from just before its first change.
  bool jacobian(const std::vector<double>& x, double fraction, const Eigen::VectorXd& r0,
                const std::vector<FlightRecord>& flown, Eigen::MatrixXd* J) {
    J->resize(r0.size(), static_cast<int>(x.size()));
    for (std::size_t j = 0; j < x.size(); ++j) {
      // An unknown at its upper bound: differences look down from it.
      const double h = (family_.starts_at_upper_bound(j) ? -kDifferenceStep : kDifferenceStep) *
                       family_.unknown_scale(j);
      std::vector<double> xj = x;
      xj[j] += h;
      Eigen::VectorXd rj;
      double ignored = 0.0;
      if (!evaluate(xj, fraction, &rj, &ignored, nullptr, &flown)) return false;
      J->col(static_cast<int>(j)) = (rj - r0) / (h / family_.unknown_scale(j));
    }
    return true;
  }

  // A plan that meets its tolerances by less than kShortenedRatio (the first solve ended there
  // and no shorter plan kept that margin) is solved on towards kTargetRatio: a crane that is not
  // exactly the model leaves a few hundredths of the tolerance more. The polished plan replaces
  // it where it keeps more margin and ends at most kMarginDurationShare later (often a command
  // sample). False when an evaluation was refused.
  bool keep_margin(std::vector<double>& x, double fraction, double* ratio) {
    if (*ratio <= kShortenedRatio) return true;
    std::vector<double> polished = x;
    double polished_ratio = kInfeasible;
    Eigen::MatrixXd jacobian;  // fresh: the one carried along led the solve to this point
    if (!solve(polished, fraction, kTargetRatio, &polished_ratio, &jacobian)) return false;
    if (polished_ratio < *ratio &&
        family_.plan_at(polished, fraction).duration_s() <=
            (1.0 + kMarginDurationShare) * family_.plan_at(x, fraction).duration_s()) {
      x = std::move(polished);
      *ratio = polished_ratio;
    }
    return true;
  }

  // The solve finds a plan that meets the tolerances, not the shortest one: a continuation pins
  // the duration (the family's continuous one) a step below the last accepted plan and solves
  // again from it (the Jacobian carried along), accepting plans that keep kShortenedRatio of
  // margin and whose flown duration does not grow; the step grows on success and halves on
  // failure down to kDurationResolution_s. A plan left less than kAimAtTarget_s beyond the
  // families' target (good_enough_s_, on the command sample grid) is pinned once more at the
  // target itself, to the sample: the continuation's resolution is coarser than the gap. Leaves
  // the shortest accepted plan in x. False when an evaluation was refused.
  bool shorten(std::vector<double>& x, double fraction, double* ratio, Eigen::MatrixXd* J) {
    const double period = longest_period_s(r_);
    double step = kFirstShorteningStep * period;
    double duration = family_.pinned_duration_s(x, fraction);
    double flown_s = family_.plan_at(x, fraction).duration_s();
    // Solves pinned at pinned_s; keeps the trial where it is accepted.
    const auto try_pinned = [&](double pinned_s, double resolution_s, bool* accepted) {
      pin_ = Pin{pinned_s, resolution_s};
      std::vector<double> trial = x;
      double trial_ratio = kInfeasible;
      Eigen::MatrixXd trial_J = *J;
      if (!solve(trial, fraction, kShortenedRatio, &trial_ratio, &trial_J)) return false;
      const double trial_duration = family_.pinned_duration_s(trial, fraction);
      const double trial_flown_s = family_.plan_at(trial, fraction).duration_s();
      *accepted = trial_ratio <= kShortenedRatio && trial_duration < duration &&
                  trial_flown_s <= flown_s;
      if (*accepted) {
        x = std::move(trial);
        *ratio = trial_ratio;
        *J = std::move(trial_J);
        duration = trial_duration;
        flown_s = trial_flown_s;
      }
      return true;
    };
    bool accepted = false;
    while (step >= kDurationResolution_s) {
      if (!try_pinned(duration - step, kDurationResolution_s, &accepted)) return false;
      step *= accepted ? 1.5 : 0.5;
    }
    const double sample_s = 1.0 / r_.sample_hz;
    const double target_s = std::floor(good_enough_s_ / sample_s + 1e-9) * sample_s;
    const double beyond_s = flown_s - target_s;
    if (beyond_s > 0.0 && beyond_s < kAimAtTarget_s &&
        !try_pinned(duration - beyond_s, sample_s, &accepted)) {
      return false;
    }
    pin_.reset();
    return true;
  }

  // Damped Gauss-Newton (Levenberg-Marquardt) on the residuals with Broyden updates of the
  // Jacobian between finite-difference ones, from *J when it is given. Stops once the worst
  // ratio (on the screening window) is at most target_ratio; leaves the last accepted point in
  // x and its worst ratio on the full window. False when an evaluation was refused.
  bool solve(std::vector<double>& x, double fraction, double target_ratio, double* best_ratio,
             Eigen::MatrixXd* jacobian_io) {
    // Trials fly the screening window; the point the solve ends at, the full one.
    window_periods_ = kScreenPeriods;
    if (!iterate(x, fraction, target_ratio, best_ratio, jacobian_io)) return false;
    window_periods_ = kResidualWindowPeriods;
    Eigen::VectorXd full;
    return evaluate(x, fraction, &full, best_ratio);
  }

  bool iterate(std::vector<double>& x, double fraction, double target_ratio, double* best_ratio,
               Eigen::MatrixXd* jacobian_io) {
    Eigen::VectorXd r;
    double ratio = 0.0;
    std::vector<FlightRecord> flown;  // x's flights
    if (!evaluate(x, fraction, &r, &ratio, &flown)) return false;
    *best_ratio = ratio;
    Eigen::MatrixXd& J = *jacobian_io;
    bool fresh = false;
    double damping = 1e-3;
    const auto done = [&] {
      return *best_ratio <= target_ratio &&
             (!pin_ || std::abs(family_.pinned_duration_s(x, fraction) - pin_->duration_s) <=
                           0.5 * pin_->resolution_s);
    };
    // A pinned solve starts next to a plan and counts every trial. An unpinned one counts its
    // accepted steps and its Jacobians, not the retries on a fresh Jacobian with more damping:
    // far from a solution (a long slew's drain spikes) its first steps overshoot, and each retry
    // costs one flight where a Jacobian costs one per unknown.
    const int iterations = pin_ ? kMaxPinnedIterations : kMaxIterations;
    std::vector<double> norms{r.squaredNorm()};  // |r|^2 after each iteration
    const auto budget_left = [&](int it) {
      if (it < iterations) return true;
      if (pin_ || it >= kMaxConvergingIterations) return false;
      return norms.back() <= kConvergingShare * norms[norms.size() - 1 - kConvergingSpan];
    };
    // The trial that met the tolerances with kShortenedRatio's margin by the most, where the
    // steps the residuals' norm accepts did not: the solve ends there if its last accepted point
    // misses the tolerances.
    std::vector<double> met;
    double met_ratio = kInfeasible;
    for (int it = 0; budget_left(it) && !done();) {
      if (!fresh && J.size() == 0) {
        if (!jacobian(x, fraction, r, flown, &J)) return false;
        fresh = true;
      }
      Eigen::MatrixXd normal = J.transpose() * J;
      normal.diagonal() *= 1.0 + damping;
      normal.diagonal().array() += 1e-12;
      const Eigen::VectorXd step = -normal.ldlt().solve(J.transpose() * r);
      std::vector<double> trial = x;
      for (std::size_t j = 0; j < x.size(); ++j) {
        trial[j] += step(static_cast<int>(j)) * family_.unknown_scale(j);
      }
      Eigen::VectorXd rt;
      double trial_ratio = 0.0;
      std::vector<FlightRecord> trial_flown;
      if (!evaluate(trial, fraction, &rt, &trial_ratio, &trial_flown)) return false;
      if (trial_ratio <= kShortenedRatio && trial_ratio < met_ratio) {
        met = trial;
        met_ratio = trial_ratio;
      }
      if (rt.squaredNorm() < r.squaredNorm()) {
        // Broyden's rank-one update keeps the Jacobian consistent with the step just taken.
        J += (rt - r - J * step) * step.transpose() / step.squaredNorm();
        x = trial;
        r = rt;
        flown = std::move(trial_flown);
        *best_ratio = trial_ratio;
        damping = std::max(damping * 0.3, 1e-7);
        fresh = false;
        ++it;
        norms.push_back(r.squaredNorm());
      } else if (!fresh) {
        J.resize(0, 0);  // a stale Jacobian misled the step: recompute it here
        ++it;
        norms.push_back(r.squaredNorm());
      } else {
        damping *= 10.0;
        if (damping > 1e6) break;
        if (pin_) ++it;
      }
    }
    if (*best_ratio > 1.0 && !met.empty()) {
      x = std::move(met);
      *best_ratio = met_ratio;
    }
    return true;
  }

  const ManeuverRequest& r_;
  const SolveFamily& family_;
  bool exhaustive_;
  SlowMode slow_mode_;
  double joint_row_weight_;
  double good_enough_s_;
  const std::function<bool()>& count_;
  std::vector<double> cables_;
  std::array<AxisSetup, kAxisCount> axes_{};
  std::vector<double> swing_allowance_rad_;  // per design cable, from the seed's swing peak
  // The duration the continuation pins, within half its resolution (shorten()).
  struct Pin {
    double duration_s;
    double resolution_s;
  };
  std::optional<Pin> pin_;
  double window_periods_{kResidualWindowPeriods};  // residual window of the next flights
};

}  // namespace

FamilySearchOutcome family_min_time(const ManeuverRequest& r, const SolveFamily& family,
                                    bool exhaustive, SlowMode slow_mode,
                                    double joint_row_weight, double good_enough_s,
                                    const std::function<bool()>& count_evaluation) {
  return FamilySolve(r, family, exhaustive, slow_mode, joint_row_weight, good_enough_s,
                     count_evaluation)
      .run();
}

}  // namespace swingfree::detail
