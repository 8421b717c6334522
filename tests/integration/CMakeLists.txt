# Server tests. `server_tests`: the service's parts in-process (GoogleTest, one CTest entry per
# test). `integration.*`: the real swingfree-server binary on a free loopback port with a
# temporary database, driven by curl and sqlite3 (scenarios.sh), one CTest entry per scenario.
add_executable(server_tests
  sha256_test.cpp
  server_config_test.cpp
  metrics_test.cpp
  commands_csv_test.cpp
  openapi_routes_test.cpp
  simulation_solver_test.cpp
  job_service_test.cpp
)
target_link_libraries(server_tests PRIVATE swingfree::server GTest::gtest_main)
gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)
