# Browser tests of the live page (issue 4): headless Chromium (Debian's /usr/bin/chromium) driven by
# playwright-core (pinned in package-lock.json) against the real `stereomocap serve` on loopback ports.
# Screenshots go to ${CMAKE_BINARY_DIR}/artifacts/screenshots. SMC_SANITIZED names the sanitizers of the build
# (empty in a release build): the latency test asserts the tail only without them.
find_program(SMC_NODE node)
find_program(SMC_CHROMIUM NAMES chromium chromium-browser)
if(SMC_NODE AND SMC_CHROMIUM)
  set(sanitizers "")
  if(SMC_SANITIZE)  # as cmake/sanitizers.cmake reads it (the option's default is OFF)
    set(sanitizers "${SMC_SANITIZE}")
  endif()
  add_test(NAME web_viewer COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run.sh)
  set_tests_properties(web_viewer PROPERTIES LABELS "web" TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "SMC_BINARY=$<TARGET_FILE:stereomocap>;SMC_BUNDLED_RECORDING=${PROJECT_SOURCE_DIR}/recordings/sample;SMC_CHROMIUM=${SMC_CHROMIUM};SMC_ARTIFACTS_DIR=${CMAKE_BINARY_DIR}/artifacts/screenshots;SMC_SANITIZED=${sanitizers}")
else()
  message(WARNING "node or chromium not found: the browser tests are not registered")
endif()
