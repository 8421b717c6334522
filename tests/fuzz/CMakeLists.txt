# The fuzz targets, one per parser of outside input. Every build with tests replays each one's
# seed corpus (tests/fuzz/corpus/<name>/) and past findings (tests/fuzz/regressions/<name>/) once,
# as the CTest entry fuzz_replay.<name> (label fuzz), through replay_main.cpp; the folders are read
# when the test runs, so a finding added there is replayed without reconfiguring. With clang and
# -DSWINGFREE_BUILD_FUZZERS=ON (normally with SWINGFREE_SANITIZE=address,undefined) each is also
# a libFuzzer target <name>_fuzz, which scripts/fuzz.sh runs for a bounded time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(SWINGFREE_FUZZ_TARGETS)
function(swingfree_fuzz_target name)
  # The target's input function, compiled once for both executables.
  add_library(${name}_fuzz_input OBJECT ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz_input PUBLIC ${ARGN})
  add_executable(${name}_replay replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${name}_fuzz_input)
  set(targets ${name}_replay)
  if(SWINGFREE_BUILD_FUZZERS)
    add_executable(${name}_fuzz)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name}_fuzz PRIVATE ${name}_fuzz_input)
    list(APPEND targets ${name}_fuzz)
  endif()
  set(SWINGFREE_FUZZ_TARGETS ${SWINGFREE_FUZZ_TARGETS} ${targets} PARENT_SCOPE)
  add_test(NAME fuzz_replay.${name}
           COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay.${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
endfunction()

swingfree_fuzz_target(maneuver_request swingfree::api)
swingfree_fuzz_target(model_json swingfree::api)
swingfree_fuzz_target(grid_json swingfree::api)
swingfree_fuzz_target(run_log_csv swingfree::api)
swingfree_fuzz_target(command_csv swingfree::api)
swingfree_fuzz_target(diagnosis_request swingfree::server)
swingfree_fuzz_target(query_params swingfree::server PkgConfig::FUZZ_HTTPLIB)
swingfree_fuzz_target(request_framing swingfree::server)
# The server's private headers (http_support.hpp, request_framing.hpp).
target_include_directories(query_params_fuzz_input PRIVATE ${PROJECT_SOURCE_DIR}/server/src)
target_include_directories(request_framing_fuzz_input PRIVATE ${PROJECT_SOURCE_DIR}/server/src)

# `cmake --build . --target fuzzers` builds them all (the replays, and the libFuzzer targets).
add_custom_target(fuzzers DEPENDS ${SWINGFREE_FUZZ_TARGETS})
