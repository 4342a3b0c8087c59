file(GLOB ROBODYN_CONTROL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_control_tests SOURCES ${ROBODYN_CONTROL_TESTS} LIBS robodyn_control robodyn_scenarios TIMEOUT 200)
