# The web frontend in Debian's headless chromium, driven by playwright-core (clients/web/tests):
# against the real swingfree-server serving the built web root. Screenshots of each step under
# build/clients/web/screenshots.
set(web_out ${PROJECT_BINARY_DIR}/clients/web)
add_test(NAME web.browser
  COMMAND bash ${PROJECT_SOURCE_DIR}/clients/web/tests/run.sh $<TARGET_FILE:swingfree-server>
          ${web_out}/www ${web_out})
set_tests_properties(web.browser PROPERTIES TIMEOUT 300 LABELS browser)
