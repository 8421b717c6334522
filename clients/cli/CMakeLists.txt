# The `swingfree` command-line tool: one file per subcommand (see subcommands.hpp).
add_executable(swingfree
  main.cpp
  cli_args.cpp
  cli_io.cpp
  interrupt.cpp
  progress_line.cpp
  simulate_command.cpp
  optimize_command.cpp
  reproduce_command.cpp
  paper_experiment.cpp
  svg_plot.cpp
  request_command.cpp
  precompute_command.cpp
  shard.cpp
  merge_command.cpp
  service_client.cpp
  diagnose_command.cpp
  diagnosis_html.cpp
)
target_include_directories(swingfree PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(swingfree PRIVATE swingfree::server swingfree::storage swingfree::api
  swingfree::sim swingfree::plan swingfree::diagnose
  PkgConfig::HTTPLIB)
