# Every .cc in this folder belongs to the module (so files can be added without editing here).
find_package(nlohmann_json 3 REQUIRED)  # trajectory recording as JSON lines
file(GLOB ROBODYN_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
robodyn_module(sim SOURCES ${ROBODYN_SIM_SOURCES} DEPS common spatial model dynamics contact
               PRIVATE_LIBS nlohmann_json::nlohmann_json)
