# Simulation tests: the physics (pendulum, servos, constraints, convergence, linear model) and the
# drive-chain, payload and sensor effects in the simulator.
add_executable(sim_tests
  rate_profile_test.cpp
  shaped_step_test.cpp
  pendulum_test.cpp
  constraint_reference_test.cpp
  servo_test.cpp
  convergence_test.cpp
  linear_model_test.cpp
  actuator_effects_test.cpp
  payload_sensor_effects_test.cpp
  state_layout_test.cpp
  simulation_stepper_test.cpp
  forkable_run_test.cpp
)
target_link_libraries(sim_tests PRIVATE swingfree::sim Eigen3::Eigen GTest::gtest_main)
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
