# Every *_test.cc in this folder is part of the module's test executable, with the two layout
# probes (one compiled with NDEBUG, one without).
file(GLOB ROBODYN_SPATIAL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
robodyn_test(robodyn_spatial_tests SOURCES ${ROBODYN_SPATIAL_TESTS} layout_probe_with_ndebug.cc
             layout_probe_without_ndebug.cc LIBS robodyn_spatial)
target_include_directories(robodyn_spatial_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
