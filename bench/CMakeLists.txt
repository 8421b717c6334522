# `bench`: Google Benchmark executable; run it with scripts/bench.sh, which prints the figures
# recorded in docs/benchmarks.md.
add_executable(bench
  simulate_bench.cpp
  optimize_bench.cpp
  diagnose_bench.cpp
)
target_link_libraries(bench PRIVATE swingfree::sim swingfree::plan swingfree::diagnose
  benchmark::benchmark_main)

# `workspace_sweep`: min_time over a seeded sample of the workspace (scripts/sweep.sh).
add_executable(workspace_sweep workspace_sweep.cpp)
target_link_libraries(workspace_sweep PRIVATE swingfree::plan)
# With the tests, the sweep can fly its plans on their independent engine (SWEEP_ENGINE=1).
if(TARGET independent_crane_plans)
  target_link_libraries(workspace_sweep PRIVATE independent_crane_plans)
  target_compile_definitions(workspace_sweep PRIVATE SWINGFREE_SWEEP_ENGINE)
endif()

# `session_load`: live sessions driven at a fixed tick rate against a running server
# (scripts/bench_sessions.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
add_executable(session_load session_load.cpp)
target_link_libraries(session_load PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
  Threads::Threads)

# `new_user_requests`: the table of docs/optimizer.md, "What a new user sees"
# (scripts/new_user_requests.sh).
add_executable(new_user_requests new_user_requests.cpp)
target_link_libraries(new_user_requests PRIVATE swingfree::plan)
