# Every *_test.cc in this folder is part of the module's test executable.
file(GLOB ROBODYN_DYNAMICS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_dynamics_tests SOURCES ${ROBODYN_DYNAMICS_TESTS} LIBS robodyn_dynamics)
