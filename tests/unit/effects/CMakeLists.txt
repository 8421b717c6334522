add_executable(effects_tests
  actuator_effects_test.cpp
  payload_sensor_effects_test.cpp
)
target_include_directories(effects_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/core)
target_link_libraries(effects_tests PRIVATE swingfree::core GTest::gtest_main)
gtest_discover_tests(effects_tests DISCOVERY_TIMEOUT 60)
