# Module scenarios: the top layer. Robot scenes (Atlas on flat ground), the balancing
# controllers by name, the balance run (in-process or over LCM), live viewer playback and
# process utilities, shared by the command line, tests, examples, benchmarks and Python.
find_package(nlohmann_json 3 REQUIRED)
file(GLOB ROBODYN_SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
robodyn_module(scenarios SOURCES ${ROBODYN_SCENARIOS_SOURCES}
               DEPS common spatial model dynamics contact sim qp viz control lcm
               PUBLIC_LIBS nlohmann_json::nlohmann_json)
