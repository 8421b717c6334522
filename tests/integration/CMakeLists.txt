# Server tests. `server_tests`: the service's parts in-process (GoogleTest, one CTest entry per
# test). `integration.*`: the real swingfree-server binary on a free loopback port with a
# temporary database, driven by curl and sqlite3 (scenarios.sh), one CTest entry per scenario.
add_executable(server_tests
  sha256_test.cpp
  server_config_test.cpp
  access_policy_test.cpp
  metrics_test.cpp
  commands_csv_test.cpp
  openapi_routes_test.cpp
  simulation_solver_test.cpp
  job_service_test.cpp
  session_store_test.cpp
)
target_link_libraries(server_tests PRIVATE swingfree::server GTest::gtest_main)
gtest_discover_tests(server_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 60)

foreach(scenario
    submit_poll_done single_flight restart_serves_cache kill9_mid_job
    kill9_keeps_acknowledged_jobs cancel queue_full job_timeout bad_input
    documents_and_listing simulate command_line)
  add_test(NAME integration.${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenarios.sh ${scenario} $<TARGET_FILE:swingfree-server>
            ${PROJECT_SOURCE_DIR}/api/openapi.yaml)
  set_tests_properties(integration.${scenario} PROPERTIES TIMEOUT 120 LABELS integration)
endforeach()

# The real optimizer behind the service, `swingfree precompute` and `swingfree request`.
foreach(scenario optimizer_end_to_end precompute_resume precompute_bad_grid diagnosis_job
    min_time_feasibility)
  add_test(NAME integration.${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/optimizer_scenarios.sh ${scenario}
            $<TARGET_FILE:swingfree-server> $<TARGET_FILE:swingfree> ${PROJECT_SOURCE_DIR}/examples)
  set_tests_properties(integration.${scenario} PROPERTIES TIMEOUT 600 LABELS integration)
endforeach()

# Live sessions: step by step equal to /v1/simulate, lifecycle, errors, limits, score.
foreach(scenario session_equals_simulate session_lifecycle session_bad_input session_limits
    session_score)
  add_test(NAME integration.${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/session_scenarios.sh ${scenario}
            $<TARGET_FILE:swingfree-server>)
  set_tests_properties(integration.${scenario} PROPERTIES TIMEOUT 120 LABELS integration)
endforeach()

# The Slurm deployment (deploy/slurm) on a private single-node Slurm the test starts itself.
add_test(NAME integration.slurm_array
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:swingfree>
          $<TARGET_FILE:swingfree-server> ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(integration.slurm_array PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77
                     LABELS "integration;slurm")

# --seed-db: two replicas on one read-only seed database; bad seed files.
foreach(scenario two_replicas bad_seed)
  add_test(NAME integration.seed_${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/seed_test.sh ${scenario}
            $<TARGET_FILE:swingfree-server> $<TARGET_FILE:swingfree>)
  set_tests_properties(integration.seed_${scenario} PROPERTIES TIMEOUT 120 LABELS integration)
endforeach()

# Access control, request ids, the access log and the connection front's limits.
foreach(scenario tokens cors request_id_and_access_log limits)
  add_test(NAME integration.access_${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/access_scenarios.sh ${scenario}
            $<TARGET_FILE:swingfree-server>)
  set_tests_properties(integration.access_${scenario} PROPERTIES TIMEOUT 120 LABELS integration)
endforeach()

# Storage faults: a full database, files that are no swingfree database.
foreach(scenario disk_full bad_database_files)
  add_test(NAME integration.storage_${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/storage_scenarios.sh ${scenario}
            $<TARGET_FILE:swingfree-server>)
  set_tests_properties(integration.storage_${scenario} PROPERTIES TIMEOUT 120 LABELS integration)
endforeach()
