add_executable(api_tests
  json_reader_test.cpp
  model_json_test.cpp
  run_log_csv_test.cpp
  bcb_json_test.cpp
  start_configuration_test.cpp
  maneuver_json_test.cpp
)
target_compile_definitions(api_tests PRIVATE
  SWINGFREE_API_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
target_link_libraries(api_tests PRIVATE swingfree::api GTest::gtest_main)
gtest_discover_tests(api_tests DISCOVERY_TIMEOUT 60)
