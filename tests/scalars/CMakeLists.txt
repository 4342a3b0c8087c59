# Every *_test.cc in this folder is part of the scalars module's test executable.
file(GLOB ROBODYN_SCALARS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_scalars_tests SOURCES ${ROBODYN_SCALARS_TESTS} LIBS robodyn_scalars robodyn_sim TIMEOUT 120)
