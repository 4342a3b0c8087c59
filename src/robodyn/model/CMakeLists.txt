# Every .cc in this folder belongs to the module (so files can be added without editing here).
find_package(tinyxml2 REQUIRED)
file(GLOB ROBODYN_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
robodyn_module(model SOURCES ${ROBODYN_MODEL_SOURCES} DEPS common spatial PRIVATE_LIBS tinyxml2::tinyxml2)
