# End-to-end tests of the real `swingfree` binary; each scenario is its own CTest entry.
foreach(scenario help preset model_file negative_start bcb reproduce bad_csv bad_model bad_start usage)
  add_test(NAME cli.simulate.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulate_test.sh ${scenario} $<TARGET_FILE:swingfree>
                   ${PROJECT_SOURCE_DIR}/tests/unit/api/fixtures)
  set_tests_properties(cli.simulate.${scenario} PROPERTIES TIMEOUT 60)
endforeach()

# `swingfree optimize`: result JSON, command CSV replayed by simulate, determinism, SIGINT, errors.
foreach(scenario help commands_csv deterministic cancel infeasible bad_request)
  add_test(NAME cli.optimize.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimize_test.sh ${scenario} $<TARGET_FILE:swingfree>
                   ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(cli.optimize.${scenario} PROPERTIES TIMEOUT 120)
endforeach()

# `swingfree reproduce`: the paper's 2x2 experiment pinned with tolerances (four optimizations).
add_test(NAME cli.reproduce COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproduce_test.sh
                                    $<TARGET_FILE:swingfree>)
set_tests_properties(cli.reproduce PROPERTIES TIMEOUT 300)

# `swingfree diagnose`: a withheld transport delay found from simulated runs; bad input.
foreach(scenario help transport_delay bad_input)
  add_test(NAME cli.diagnose.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/diagnose_test.sh ${scenario} $<TARGET_FILE:swingfree>)
  set_tests_properties(cli.diagnose.${scenario} PROPERTIES TIMEOUT 120)
endforeach()

# `swingfree precompute --shard` and `swingfree merge`: partition, merged == single, conflicts, bad files.
foreach(scenario shards_partition merge_equals_single merge_equals_single_default_solver merge_conflict merge_bad_input shard_bad_option)
  add_test(NAME cli.merge.${scenario}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/merge_test.sh ${scenario} $<TARGET_FILE:swingfree>)
  set_tests_properties(cli.merge.${scenario} PROPERTIES TIMEOUT 120)
endforeach()
