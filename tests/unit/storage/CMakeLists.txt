add_executable(storage_tests
  database_test.cpp
  maneuver_store_test.cpp
  maneuver_merge_test.cpp
)
target_link_libraries(storage_tests PRIVATE swingfree::storage GTest::gtest_main)
gtest_discover_tests(storage_tests DISCOVERY_TIMEOUT 60)
