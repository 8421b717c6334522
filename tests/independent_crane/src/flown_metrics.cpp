#include "independent_crane/flown_metrics.hpp"

#include <algorithm>

#include "independent_crane/fly.hpp"
#include "swingfree/sim/payload.hpp"

namespace independent_crane {

using namespace swingfree;

ManeuverMetrics metrics_on_engine(const Crane& crane, const ManeuverRequest& r,
                                  const ManeuverPlan& plan) {
  MetricsSpec spec =
      make_metrics_spec(crane.model, plan.duration_s(), r.end, r.residual_tolerance_pct,
                        r.position_tolerance_rad, r.cable_tolerance_m);
  spec.hold_from_s =
      spec.command_end_s +
      pendulum_period_s(crane.model.geometry, std::max(r.start.cable_m, r.end.cable_m));
  // The load's swing, not a swing sensor's report of it: a sensor offset or delay moves no load.
  Crane load = crane;
  load.model.effects.sensor_offset_tangential_rad = 0.0;
  load.model.effects.sensor_offset_radial_rad = 0.0;
  load.model.effects.sensor_delay_s = 0.0;
  const JointCommands commands = plan.commands();
  const MeasuredRun run = fly(load, commands, r.start, spec.window_end_s + 2.0 / r.sample_hz,
                              SensorModel::exact(r.sample_hz));
  MetricsSink sink(crane.model, commands, r.start, spec);
  for (std::size_t k = 0; k < run.size(); ++k) {
    Sample s;
    s.t_s = static_cast<double>(k) / run.sample_hz;
    for (int a = 0; a < kAxisCount; ++a) {
      s.cmd_rate[a] = commands.axis[a].rate_at(s.t_s);
      s.joint[a] = run.joint[a][k];
      s.joint_rate[a] = k == 0 ? 0.0 : (run.joint[a][k] - run.joint[a][k - 1]) * run.sample_hz;
    }
    s.swing_tangential_rad = run.swing_tangential_rad[k];
    s.swing_radial_rad = run.swing_radial_rad[k];
    if (!sink.on_sample(s)) break;
  }
  return sink.result();
}

}  // namespace independent_crane
