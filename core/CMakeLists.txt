# The core: value types and pure functions, no I/O, no JSON, no threads. Three libraries ("rooms"),
# each linking only the ones below it: sim <- plan, sim <- diagnose (docs/architecture.md).

# swingfree_core_room(<room> SOURCES ... [LINKS ...]): the static library swingfree_<room>
# (alias swingfree::<room>) with its public headers in <room>/include. The core never reads errno;
# without it the math calls in the hot loops can be inlined.
function(swingfree_core_room room)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  add_library(swingfree_${room} ${ARG_SOURCES})
  add_library(swingfree::${room} ALIAS swingfree_${room})
  target_include_directories(swingfree_${room} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(swingfree_${room} PUBLIC ${ARG_LINKS})
  target_compile_options(swingfree_${room} PRIVATE -fno-math-errno)
endfunction()

add_subdirectory(sim)
add_subdirectory(plan)
add_subdirectory(diagnose)
