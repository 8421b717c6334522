include(GoogleTest)

# One GoogleTest executable per layer; gtest_discover_tests makes each test its own CTest entry.
add_subdirectory(independent_crane)
add_subdirectory(unit/sim)
add_subdirectory(unit/plan)
add_subdirectory(unit/diagnose)
add_subdirectory(unit/api)
add_subdirectory(unit/storage)
add_subdirectory(cli)
add_subdirectory(integration)
add_subdirectory(web)
add_subdirectory(deploy)
add_subdirectory(load)
