# Every .cc in this folder belongs to the module (so files can be added without editing here).
file(GLOB ROBODYN_SPATIAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
robodyn_module(spatial SOURCES ${ROBODYN_SPATIAL_SOURCES} DEPS common)
# Frame-tag checking changes the data layout of every spatial type, so it is a public
# property of the build (spatial/frame_tag.h), never taken from NDEBUG.
option(ROBODYN_CHECK_FRAMES "Tag spatial quantities with their frames and check them (slower, larger)" OFF)
target_compile_definitions(robodyn_spatial PUBLIC ROBODYN_CHECK_FRAMES=$<BOOL:${ROBODYN_CHECK_FRAMES}>)
