# swingfree-server — HTTP/JSON maneuver service: routes, job queue and workers, metrics.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# Embed api/openapi.yaml as a byte array; editing the YAML re-runs this at the next build.
set(SWINGFREE_OPENAPI_YAML ${PROJECT_SOURCE_DIR}/api/openapi.yaml)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SWINGFREE_OPENAPI_YAML})
file(READ ${SWINGFREE_OPENAPI_YAML} openapi_hex HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," OPENAPI_BYTES "${openapi_hex}")
configure_file(src/openapi_document.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp @ONLY)

# Everything but main(), so tests can drive the service in-process.
add_library(swingfree_server_lib
  src/sha256.cpp
  src/commands_csv.cpp
  src/metrics.cpp
  src/job_service.cpp
  src/server_config.cpp
  src/routes.cpp
  src/http_support.cpp
  src/maneuver_routes.cpp
  src/diagnosis_routes.cpp
  src/job_routes.cpp
  src/simulate_route.cpp
  src/operation_routes.cpp
  src/http_api.cpp
  src/simulation_solver.cpp
  src/solver_registry.cpp
  src/optimizer_solver.cpp
  src/diagnosis_jobs.cpp
  src/simulate_endpoint.cpp
  src/run_columns.cpp
  src/session.cpp
  src/session_store.cpp
  src/session_score.cpp
  src/session_routes.cpp
  src/web_root.cpp
  src/request_framing.cpp
  src/buffered_socket_stream.cpp
  src/guarded_server.cpp
  src/access_log.cpp
  src/access_control.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/openapi_document.cpp
)
add_library(swingfree::server ALIAS swingfree_server_lib)
target_include_directories(swingfree_server_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(swingfree_server_lib
  PUBLIC swingfree::storage swingfree::api swingfree::sim swingfree::plan swingfree::diagnose
         nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::HTTPLIB)

add_executable(swingfree-server src/main.cpp)
target_link_libraries(swingfree-server PRIVATE swingfree_server_lib PkgConfig::HTTPLIB)

# The web frontend's folder in the build tree (clients/web copies it there) and once installed.
include(GNUInstallDirs)
target_compile_definitions(swingfree_server_lib PRIVATE
  SWINGFREE_WEB_BUILD_DIR="${PROJECT_BINARY_DIR}/clients/web/www"
  SWINGFREE_WEB_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/swingfree/web")
