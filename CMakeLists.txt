cmake_minimum_required(VERSION 3.20)
project(swingfree VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SWINGFREE_BUILD_TESTS "Build the GoogleTest suites and integration tests" ON)
option(SWINGFREE_BUILD_BENCHMARKS "Build the Google Benchmark target `bench`" ON)

option(SWINGFREE_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang)" OFF)
set(SWINGFREE_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined or thread (scripts/test_sanitizers.sh)")

add_compile_options(-Wall -Wextra -Wpedantic)
if(SWINGFREE_SANITIZE)
  # A report stops the process, so a test that triggers one fails.
  add_compile_options(-fsanitize=${SWINGFREE_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${SWINGFREE_SANITIZE})
endif()
if(SWINGFREE_BUILD_FUZZERS)
  # Coverage for libFuzzer in every library; only the fuzz targets link its main().
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

add_subdirectory(core)
add_subdirectory(api)
add_subdirectory(storage)
add_subdirectory(server)
add_subdirectory(clients/cli)
include(GNUInstallDirs)
add_subdirectory(clients/web)

if(SWINGFREE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

# The fuzz targets' replays are tests of every build; the libFuzzer targets need clang.
if(SWINGFREE_BUILD_TESTS OR SWINGFREE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

if(SWINGFREE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
