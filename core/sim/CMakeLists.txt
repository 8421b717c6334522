# swingfree::sim — the crane model (servos, payload, drive-chain, payload and sensor effects), the
# joint-rate commands and the simulator that integrates them; also the two small pieces both
# rooms above share: RequestIssue and the bounded local NLopt minimization.
swingfree_core_room(sim
  SOURCES
    src/crane_model.cpp
    src/servo.cpp
    src/rate_profile.cpp
    src/bang_coast_bang.cpp
    src/shaped_step.cpp
    src/payload.cpp
    src/simulator.cpp
    src/simulation_stepper.cpp
    src/forkable_run.cpp
    src/sensor_stage.cpp
    src/payload_replay.cpp
    src/nlopt_local.cpp
  LINKS NLopt::nlopt)
