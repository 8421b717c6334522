# libFuzzer targets, one per parser of outside input (scripts/fuzz.sh runs each for a bounded
# time on its seed corpus in tests/fuzz/corpus/<target>/). Built with clang and
# -DSWINGFREE_BUILD_FUZZERS=ON, normally with SWINGFREE_SANITIZE=address,undefined.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZ_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

set(SWINGFREE_FUZZ_TARGETS)
# Each target also replays its seeds and past findings (tests/fuzz/regressions/<name>/) once,
# as the CTest entry fuzz_replay.<name>.
function(swingfree_fuzz_target name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
  set(SWINGFREE_FUZZ_TARGETS ${SWINGFREE_FUZZ_TARGETS} ${name}_fuzz PARENT_SCOPE)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
  add_test(NAME fuzz_replay.${name} COMMAND ${name}_fuzz -runs=0 ${inputs})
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
target_include_directories(query_params_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/server/src)
target_include_directories(request_framing_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/server/src)

# `cmake --build . --target fuzzers` builds them all.
add_custom_target(fuzzers DEPENDS ${SWINGFREE_FUZZ_TARGETS})
