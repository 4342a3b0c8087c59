# Every *_test.cc in this folder is part of the module's test executable.
file(GLOB ROBODYN_SPATIAL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_spatial_tests SOURCES ${ROBODYN_SPATIAL_TESTS} LIBS robodyn_spatial)
