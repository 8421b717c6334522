#include "slow_mode_hold.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "swingfree/plan/metrics.hpp"
#include "swingfree/sim/payload.hpp"
#include "swingfree/sim/servo.hpp"

namespace swingfree::detail {

SlowModeHold slow_mode_hold(const ManeuverRequest& r, const ManeuverPlan& plan,
                            double horizon_s) {
  const JointCommands commands = plan.commands();
  const double tf = plan.duration_s();
  const double longest =
      pendulum_period_s(r.model.geometry, std::max(r.start.cable_m, r.end.cable_m));
  const double window_end =
      kResidualWindowPeriods * pendulum_period_s(r.model.geometry, r.end.cable_m);
  const double step = kHoldStepPeriods * longest;
  const int holds = static_cast<int>(std::max(0.0, std::floor((horizon_s - tf) / step))) + 1;
  // Each hold's window start (one longest period after its end) and end, in one non-decreasing
  // list of times for one integration per axis.
  std::vector<std::pair<double, int>> at;  // (time, 2 * hold index + 0 start / 1 end)
  for (int k = 0; k < holds; ++k) {
    at.emplace_back(tf + k * step + longest, 2 * k);
    at.emplace_back(tf + k * step + window_end, 2 * k + 1);
  }
  std::sort(at.begin(), at.end());
  std::vector<double> times;
  for (const auto& entry : at) times.push_back(entry.first);
  std::vector<double> worst_creep(holds, 0.0);
  for (Axis a : {Axis::slew, Axis::luff}) {
    const RateProfile& command = commands.axis[static_cast<int>(a)];
    const ServoParams& p = r.model.actuators.of(a);
    double start_error = 0.0;
    if (command.empty() || !servo_rest_position_error(p, &start_error)) continue;
    const std::vector<double> e = servo_position_errors_rad(p, command, start_error, times);
    std::vector<double> by_slot(at.size());
    for (std::size_t n = 0; n < at.size(); ++n) by_slot[at[n].second] = e[n];
    for (int k = 0; k < holds; ++k) {
      const double creep = std::abs(by_slot[2 * k] - by_slot[2 * k + 1]) / p.gear_ratio;
      worst_creep[k] = std::max(worst_creep[k], creep);
    }
  }
  SlowModeHold out{worst_creep[0], std::nullopt};
  for (int k = 0; k < holds && !out.hold_s; ++k) {
    if (worst_creep[k] <= kHeldCreep * r.position_tolerance_rad) out.hold_s = k * step;
  }
  return out;
}

}  // namespace swingfree::detail
