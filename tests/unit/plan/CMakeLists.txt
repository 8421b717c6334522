add_executable(plan_tests
  plan_encoding_test.cpp
  metrics_test.cpp
  validate_test.cpp
  known_optimum_test.cpp
  paper_experiment_test.cpp
  min_time_test.cpp
  robust_test.cpp
  solver_behaviour_test.cpp
  workspace_test.cpp
  reference_duration_test.cpp
  slew_pulse_train_test.cpp
)
target_link_libraries(plan_tests PRIVATE swingfree::plan GTest::gtest_main)
gtest_discover_tests(plan_tests DISCOVERY_TIMEOUT 60)
