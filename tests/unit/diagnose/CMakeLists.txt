# Diagnosis tests: withheld-effect validation on runs of the independent engine
# (tests/independent_crane), stage separation, localization, bad input. `diagnosis_confusion` is
# the full sweep behind scripts/confusion_matrix.sh (not a test).
add_library(diagnosis_synthetic STATIC synthetic_runs.cpp withheld_effects.cpp diagnosis_cases.cpp)
target_link_libraries(diagnosis_synthetic PUBLIC independent_crane swingfree::diagnose)

add_executable(diagnose_tests
  diagnosis_run_test.cpp
  diagnosis_stages_test.cpp
  withheld_effect_test.cpp
  heldout_figures_test.cpp
  outside_library_test.cpp
  joint_only_gap_test.cpp
)
target_link_libraries(diagnose_tests PRIVATE diagnosis_synthetic GTest::gtest_main)
gtest_discover_tests(diagnose_tests DISCOVERY_TIMEOUT 60)

# The wire side: measured runs from CSV, effects in the model JSON, the report JSON.
add_executable(diagnosis_api_tests diagnosis_api_test.cpp)
target_link_libraries(diagnosis_api_tests PRIVATE diagnosis_synthetic swingfree::api GTest::gtest_main)
gtest_discover_tests(diagnosis_api_tests DISCOVERY_TIMEOUT 60)

add_executable(diagnosis_confusion confusion_matrix.cpp)
target_link_libraries(diagnosis_confusion PRIVATE diagnosis_synthetic)

# The closed loop: plans optimized on the nominal and on the calibrated model, flown on the true
# crane. `diagnosis_closed_loop` prints the table behind scripts/closed_loop.sh.
add_library(diagnosis_closed_loop_cases STATIC closed_loop.cpp)
target_link_libraries(diagnosis_closed_loop_cases PUBLIC diagnosis_synthetic independent_crane_plans
  swingfree::api)
add_executable(diagnosis_closed_loop closed_loop_table.cpp)
target_link_libraries(diagnosis_closed_loop PRIVATE diagnosis_closed_loop_cases)
add_executable(diagnosis_closed_loop_tests closed_loop_test.cpp)
target_link_libraries(diagnosis_closed_loop_tests PRIVATE diagnosis_closed_loop_cases
  GTest::gtest_main)
gtest_discover_tests(diagnosis_closed_loop_tests DISCOVERY_TIMEOUT 60)
