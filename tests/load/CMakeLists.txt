# Load and abuse tests: the real swingfree-server on loopback under hostile and heavy clients
# (Python 3, standard library only), each bounded in count and time. Label `load`; the mixed
# load runs 20 s here (scripts/load_test.sh runs it for a minute).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(scenario half_request_lines idle_connections slow_headers oversized stalled_body large_diagnoses)
  add_test(NAME load.${scenario}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/abuse.py ${scenario}
            $<TARGET_FILE:swingfree-server>)
  set_tests_properties(load.${scenario} PROPERTIES TIMEOUT 120 LABELS "load;abuse"
                       RUN_SERIAL TRUE)
endforeach()
add_test(NAME load.mixed
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mixed_load.py
          $<TARGET_FILE:swingfree-server> 20)
set_tests_properties(load.mixed PROPERTIES TIMEOUT 240 LABELS load RUN_SERIAL TRUE)
