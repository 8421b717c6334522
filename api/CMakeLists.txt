# swingfree::api — the wire format: model JSON, BCB specs, start configurations, run-log CSV and
# the optimizer's request/result JSON, converting user units (deg, deg/s) to the core's SI units.
# Errors are api::InputError.
add_library(swingfree_api
  src/input_error.cpp
  src/json_reader.cpp
  src/number_fields.cpp
  src/effects_json.cpp
  src/model_json.cpp
  src/csv_table.cpp
  src/run_log_csv.cpp
  src/bcb_json.cpp
  src/start_configuration.cpp
  src/grid_json.cpp
  src/maneuver_json.cpp
  src/maneuver_result_json.cpp
  src/diagnosis_runs.cpp
  src/diagnosis_json.cpp
)
add_library(swingfree::api ALIAS swingfree_api)
target_include_directories(swingfree_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swingfree_api
  PUBLIC swingfree::sim swingfree::plan swingfree::diagnose nlohmann_json::nlohmann_json)
