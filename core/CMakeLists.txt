# swingfree::core — crane simulation and maneuver optimization. No I/O, no JSON, no threads.
add_library(swingfree_core
  src/crane_model.cpp
  src/servo.cpp
  src/rate_profile.cpp
  src/bang_coast_bang.cpp
  src/payload.cpp
  src/simulator.cpp
  src/sensor_stage.cpp
  src/payload_replay.cpp
  src/maneuver.cpp
  src/metrics.cpp
  src/plan_evaluation.cpp
  src/plan_encoding.cpp
  src/nlopt_local.cpp
  src/optimizer.cpp
  src/diagnosis_run.cpp
  src/diagnosis_stages.cpp
  src/diagnosis_effects.cpp
  src/diagnosis_fit.cpp
  src/diagnosis.cpp
)
add_library(swingfree::core ALIAS swingfree_core)
target_include_directories(swingfree_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swingfree_core PUBLIC Eigen3::Eigen NLopt::nlopt)
# The core never reads errno; without it the math calls in the hot loop can be inlined.
target_compile_options(swingfree_core PRIVATE -fno-math-errno)
