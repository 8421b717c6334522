# The web frontend: static files, copied into the build tree (where a swingfree-server run from
# the build finds them) and installed beside the binaries; served at / by swingfree-server. The
# browser tests (tests/web) drive them in Debian's headless chromium.
set(SWINGFREE_WEB_OUT ${PROJECT_BINARY_DIR}/clients/web)
file(GLOB_RECURSE web_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/public/*)
add_custom_command(OUTPUT ${SWINGFREE_WEB_OUT}/www.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SWINGFREE_WEB_OUT}/www
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/public ${SWINGFREE_WEB_OUT}/www
  COMMAND ${CMAKE_COMMAND} -E touch ${SWINGFREE_WEB_OUT}/www.stamp
  DEPENDS ${web_files}
  COMMENT "web frontend -> ${SWINGFREE_WEB_OUT}/www")
add_custom_target(web_frontend ALL DEPENDS ${SWINGFREE_WEB_OUT}/www.stamp)
install(DIRECTORY public/ DESTINATION ${CMAKE_INSTALL_DATADIR}/swingfree/web)
