# Every .cc in this folder belongs to the module (so files can be added without editing here).
file(GLOB ROBODYN_SPATIAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
robodyn_module(spatial SOURCES ${ROBODYN_SPATIAL_SOURCES} DEPS common)
