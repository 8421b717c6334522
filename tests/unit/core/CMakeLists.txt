add_executable(core_tests
  rate_profile_test.cpp
  pendulum_test.cpp
  constraint_reference_test.cpp
  servo_test.cpp
  convergence_test.cpp
  linear_model_test.cpp
)
target_link_libraries(core_tests PRIVATE swingfree::core GTest::gtest_main)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
