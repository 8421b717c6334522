// Metrics of a simulated maneuver: residual swing (seed eq 12 and Tables 5/7), final joint error,
// peak rates, saturation and settle time. Computed by a SampleSink while the run streams, with no
// allocation, so the optimizer's cost functions never store a run.
#pragma once

#include <array>
#include <functional>

#include "swingfree/sim/crane_model.hpp"
#include "swingfree/sim/rate_profile.hpp"
#include "swingfree/sim/simulator.hpp"

namespace swingfree {

// What a run is measured against.
struct MetricsSpec {
  double command_end_s{0.0};  // tf: the latest axis' command end
  double window_end_s{0.0};   // tf + window periods (normally 4) at the end cable length
  double hold_from_s{0.0};    // tf + 1 period: from here on the joints should hold their targets
  std::array<double, kAxisCount> target{};     // requested end joints: rad, rad, m
  std::array<double, kAxisCount> tolerance{};  // joint tolerance for settling: rad, rad, m
  double residual_tolerance_pct{1.0};          // swing tolerance for settling
};

// Length of the residual window of seed eq 12, in pendulum periods at the end cable length.
inline constexpr double kResidualWindowPeriods = 4.0;

// Smallest swing peak a residual tolerance in % refers to: a maneuver that hardly swings (a
// 1 deg move) may leave tolerance% of 1 deg, not of its own tiny peak.
inline constexpr double kResidualReferenceFloor_rad = 0.017453292519943295;  // 1 deg

// The residual window for commands ending at command_end_s, at the end cable length:
// window_periods long (seed eq 12: kResidualWindowPeriods; a search may screen on fewer).
MetricsSpec make_metrics_spec(const CraneModel& model, double command_end_s,
                              const StartConfiguration& end, double residual_tolerance_pct,
                              double position_tolerance_rad, double cable_tolerance_m,
                              double window_periods = kResidualWindowPeriods);

// Swing angles are measured from the direction a payload at rest hangs in (straight down unless
// there is wind). "During" means samples at t <= tf, "residual" samples in (tf, window end].
struct ManeuverMetrics {
  bool completed{false};  // the run reached the window end without diverging
  // Γ = ∫ e dt over [tf, window end], e = sqrt(e1² + e2²), rad·s; linear between samples.
  double residual_cost_rad_s{0.0};
  double peak_swing_tangential_rad{0.0};  // max |e1| during the maneuver
  double peak_swing_radial_rad{0.0};      // max |e2| during the maneuver
  double residual_amplitude_tangential_rad{0.0};  // max |e1| after tf
  double residual_amplitude_radial_rad{0.0};      // max |e2| after tf
  // Residual amplitude / peak during the maneuver, in % (0 when both are 0).
  double residual_fraction_tangential_pct{0.0};
  double residual_fraction_radial_pct{0.0};
  // The larger residual amplitude over the larger swing peak (at least
  // kResidualReferenceFloor_rad), in %: what the residual tolerance bounds.
  double residual_of_peak_pct{0.0};
  // Measured minus requested joint at the window end: rad, rad, m.
  std::array<double, kAxisCount> final_joint_error{};
  // Largest |measured - requested| over the samples in [hold_from, window end]: a joint that
  // only creeps onto its target at the window end has a large one.
  std::array<double, kAxisCount> held_joint_error{};
  std::array<double, kAxisCount> peak_command_rate{};  // max |commanded rate|
  std::array<double, kAxisCount> peak_joint_rate{};    // max |measured rate|
  // An axis saturated when its amplifier input reached a limit (servo model) or its measured
  // speed came within 0.5 % of the saturated speed (any model: on ideal actuators it says the
  // servo would saturate).
  std::array<bool, kAxisCount> saturated{};
  // The first sample time after tf from which, until the window end, both swing components stay
  // within residual_tolerance_pct of the larger of the two peaks (at least
  // kResidualReferenceFloor_rad) and every joint within its
  // tolerance; NaN when that never happens inside the window. The larger peak, because a
  // component that hardly swung (the radial one of a pure slew) would otherwise never settle.
  // Never before tf: a maneuver is not done while it is still commanded.
  double settle_time_s{0.0};

  double max_residual_fraction_pct() const;
  bool any_saturated() const;
};

// Streams a run into ManeuverMetrics. The model, commands and start must be those simulated.
class MetricsSink final : public SampleSink {
 public:
  MetricsSink(const CraneModel& model, const JointCommands& commands,
              const StartConfiguration& start, const MetricsSpec& spec);
  bool on_sample(const Sample& sample) override;
  // A copy of a sink goes on with another plan's samples: one whose commands agree with this
  // sink's up to the samples seen, all of them before both plans' tf (where the spec begins to
  // matter). `commands` must outlive the sink.
  void continue_under(const JointCommands& commands, const MetricsSpec& spec);
  // The metrics so far; complete once a sample at or after the window end arrived.
  ManeuverMetrics result() const;

 private:
  struct AxisWatch {
    bool servo{false};
    ServoParams params{};
    double joint_per_motor{1.0};  // joint units per motor rad
    double rest_error_rad{0.0};   // command minus motor angle held at rest
    double near_saturated_speed{0.0};  // 99.5 % of the saturated speed, per direction
    double near_saturated_speed_neg{0.0};
  };
  bool amplifier_saturated(int axis, const Sample& s) const;
  void swing_from_rest(const Sample& s, double* e1, double* e2) const;

  const CraneModel& model_;
  const JointCommands* commands_;
  std::array<double, kAxisCount> start_joint_{};  // joints at t = 0: rad, rad, m
  MetricsSpec spec_;
  std::array<AxisWatch, kAxisCount> watch_{};

  ManeuverMetrics m_{};
  bool have_prev_{false};
  bool window_closed_{false};
  Sample prev_{};
  double prev_e1_{0.0}, prev_e2_{0.0};
  double settle_candidate_s_{0.0};  // NaN while the latest residual sample is out of tolerance
};

// Asked after every sample past tf with the metrics so far (running maxima and Γ, which only
// grow from there on); true ends the run there. Lets a search drop a trial as soon as the
// metrics already decide it, without simulating the rest of the window.
using MetricsStop = std::function<bool(const ManeuverMetrics& so_far)>;

// Simulates the commands from `start` to just past the spec's window end and returns the metrics.
// With `stop`, the run may end early: the metrics are then those so far, with completed false.
ManeuverMetrics evaluate_maneuver(const CraneModel& model, const JointCommands& commands,
                                  const StartConfiguration& start, const MetricsSpec& spec,
                                  double sample_hz, const MetricsStop& stop = {},
                                  double max_step_s = SimulationOptions{}.max_step_s);

}  // namespace swingfree
