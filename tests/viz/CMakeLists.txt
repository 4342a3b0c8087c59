# viz tests: protocol (no network), server (a C++ WebSocket test client on loopback) and
# real-browser tests (headless Chromium driven by playwright-core from node's test runner).
robodyn_test(robodyn_viz_protocol_tests SOURCES protocol_test.cc LIBS robodyn_viz)
robodyn_test(robodyn_viz_server_tests SOURCES server_test.cc LIBS robodyn_viz)
# Whether this build was meant to embed the real client (npm found, ROBODYN_VIZ_WEB on).
target_compile_definitions(robodyn_viz_server_tests PRIVATE ROBODYN_VIZ_EXPECT_WEB=$<BOOL:${ROBODYN_VIZ_HAVE_WEB}>)

# Real browser: node's test runner drives Debian's Chromium with playwright-core (installed by
# the viz module's npm ci) against browser_fixture, a scripted scene server.
add_executable(robodyn_viz_browser_fixture browser_fixture.cc ../support/models_dir.cc)
target_link_libraries(robodyn_viz_browser_fixture PRIVATE robodyn_viz)
target_include_directories(robodyn_viz_browser_fixture PRIVATE ../support)
target_compile_definitions(robodyn_viz_browser_fixture PRIVATE ROBODYN_MODELS_DIR_PATH="${ROBODYN_MODELS_DIR}")
find_program(ROBODYN_CHROMIUM NAMES chromium chromium-browser)
if(ROBODYN_VIZ_HAVE_WEB AND ROBODYN_CHROMIUM)
  add_test(NAME viz.browser
           COMMAND ${ROBODYN_NODE} --test --test-reporter=spec ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer.test.cjs)
  set_tests_properties(viz.browser PROPERTIES TIMEOUT 600 ENVIRONMENT
    "NODE_PATH=${ROBODYN_VIZ_WEB_DIR}/node_modules;ROBODYN_CHROMIUM=${ROBODYN_CHROMIUM};ROBODYN_VIZ_FIXTURE=$<TARGET_FILE:robodyn_viz_browser_fixture>;ROBODYN_VIZ_SCREENSHOTS=${CMAKE_CURRENT_BINARY_DIR}/screenshots")
elseif(NOT ROBODYN_CHROMIUM)
  robodyn_missing_oracle("Chromium" "chromium, for the browser tests")
else()
  robodyn_missing_oracle("the viewer's browser client" "npm and node, to build it")
endif()
robodyn_test(robodyn_viz_mechanism_tests SOURCES mechanism_visualizer_test.cc LIBS robodyn_viz)
# Hostile pages and clients: Origin/Host checks, flooding, descriptor exhaustion (issue #22).
robodyn_test(robodyn_viz_hardening_tests SOURCES hardening_test.cc LIBS robodyn_viz)
