# deploy/ checked against the binaries: Kubernetes manifests, Containerfile and systemd unit flags,
# variables, ports and paths (manifests_test.py); the unit through `systemd-analyze verify`.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME deploy.manifests
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/manifests_test.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:swingfree> $<TARGET_FILE:swingfree-server>)
set_tests_properties(deploy.manifests PROPERTIES TIMEOUT 120)

add_test(NAME deploy.systemd_verify
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/systemd_verify.sh
          ${PROJECT_SOURCE_DIR}/deploy/systemd/swingfree.service $<TARGET_FILE:swingfree-server>)
set_tests_properties(deploy.systemd_verify PROPERTIES TIMEOUT 60 SKIP_RETURN_CODE 77)
