# The scenarios layer's own tests (the balance runs themselves are exercised through the CLI in
# tests/lcm): where the default model is looked up.
file(GLOB ROBODYN_SCENARIOS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_scenarios_tests SOURCES ${ROBODYN_SCENARIOS_TESTS} LIBS robodyn_scenarios)
