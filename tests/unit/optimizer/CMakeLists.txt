add_executable(optimizer_tests
  plan_encoding_test.cpp
  metrics_test.cpp
  validate_test.cpp
  known_optimum_test.cpp
  paper_experiment_test.cpp
  min_time_test.cpp
  robust_test.cpp
  solver_behaviour_test.cpp
)
target_link_libraries(optimizer_tests PRIVATE swingfree::core GTest::gtest_main)
gtest_discover_tests(optimizer_tests DISCOVERY_TIMEOUT 60)
