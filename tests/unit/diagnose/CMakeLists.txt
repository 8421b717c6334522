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
)
target_link_libraries(diagnose_tests PRIVATE diagnosis_synthetic GTest::gtest_main)
gtest_discover_tests(diagnose_tests DISCOVERY_TIMEOUT 60)

# The wire side: measured runs from CSV, effects in the model JSON, the report JSON.
add_executable(diagnosis_api_tests diagnosis_api_test.cpp)
target_link_libraries(diagnosis_api_tests PRIVATE diagnosis_synthetic swingfree::api GTest::gtest_main)
gtest_discover_tests(diagnosis_api_tests DISCOVERY_TIMEOUT 60)

add_executable(diagnosis_confusion confusion_matrix.cpp)
target_link_libraries(diagnosis_confusion PRIVATE diagnosis_synthetic)
