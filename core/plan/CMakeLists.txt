# swingfree::plan — maneuver requests and plans, their encoding as optimizer coordinates, the
# metrics of a simulated plan, and the optimizer.
swingfree_core_room(plan
  SOURCES
    src/maneuver.cpp
    src/metrics.cpp
    src/plan_evaluation.cpp
    src/plan_encoding.cpp
    src/solve_family.cpp
    src/shaped_family.cpp
    src/pulse_family.cpp
    src/drain_spike.cpp
    src/return_leg.cpp
    src/slow_mode_hold.cpp
    src/family_search.cpp
    src/two_row_lp.cpp
    src/reference_duration.cpp
    src/slew_pulse_train.cpp
    src/pulse_slsqp.cpp
    src/slew_luff_pulses.cpp
    src/optimizer.cpp
  LINKS swingfree::sim Eigen3::Eigen)
