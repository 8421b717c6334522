include(GoogleTest)

# One GoogleTest executable per layer; gtest_discover_tests makes each test its own CTest entry.
add_subdirectory(unit/core)
add_subdirectory(unit/effects)
add_subdirectory(unit/api)
add_subdirectory(unit/optimizer)
add_subdirectory(unit/diagnosis)
add_subdirectory(unit/storage)
add_subdirectory(cli)
add_subdirectory(integration)
