# independent_crane: an engine of the same crane that shares nothing with the core but its public
# value types (model parameters, commands, measured runs). It makes the test data of the diagnosis
# tests and the confusion matrix, so that the diagnosis is never checked against its own simulator.
add_library(independent_crane STATIC
  src/drive.cpp
  src/load.cpp
  src/engine.cpp
  src/fly.cpp
)
target_include_directories(independent_crane PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(independent_crane PUBLIC swingfree::diagnose Eigen3::Eigen)

# Plans of the core's optimizer flown on the engine and measured by the core's metrics.
add_library(independent_crane_plans STATIC src/flown_metrics.cpp)
target_link_libraries(independent_crane_plans PUBLIC independent_crane swingfree::plan)

add_executable(independent_crane_tests test/agreement_test.cpp test/mechanisms_test.cpp
  test/plans_flown_test.cpp)
target_link_libraries(independent_crane_tests PRIVATE independent_crane_plans GTest::gtest_main)
gtest_discover_tests(independent_crane_tests DISCOVERY_TIMEOUT 60)
